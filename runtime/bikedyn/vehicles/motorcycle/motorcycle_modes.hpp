// Straight running of a motorcycle, linearised (issue 12, point 3): the eigenvalues of the
// upright steady state from a low to a high speed, labelled weave, wobble and capsize (and the
// rest as the bicycle's), by continuation in speed, and every speed where one of the three
// crosses into instability or back, found by root finding.
//
// Generic over the tyred two-wheeler models (motorcycle, bicycle_relax): the spectra are the
// bicycle's (vehicles/bicycle/bicycle_modes.hpp: steady state, exact linearisation, the lateral
// and in-plane blocks), and so are the labels of weave, capsize and castering (the stiff-tyre
// seed). What differs is the wobble:
//   - The bicycle names as its wobble the lateral tyre oscillation with the largest share of
//     steer motion at the seed speed. On the benchmark bicycle at 5 m/s the two tyre
//     oscillations (46 and 63 rad/s) are hybrids with nearly the same steer share (0.46 and
//     0.45): a tie that picks the one that, followed in speed, becomes overdamped near 31 m/s.
//   - Here the wobble is the lateral tyre oscillation with the largest share of steer motion
//     and front-tyre slip (delta, delta', alphaF) at the seed: the front frame oscillating about
//     the steer axis on the front tyre's lateral flexibility, the motorcycle literature's
//     wobble (Sharp 1971; Cossalter, Motorcycle Dynamics, 2006, ch. 5). On the benchmark
//     bicycle 0.75 against 0.60 (0.76 against 0.59 on round tyres); followed in speed it stays a steer-dominated oscillation
//     (8-11 Hz) over the whole range, and it is the one that loses stability.
// The wobble's two roots are put at mode indices kWobbleMode, kWobbleMode + 1, so that it is
// named at every speed by the index that continuation keeps, never by an ordering.
//
// Crossings: the stability of a mode is the largest real part of its roots (the weave's two
// real roots below v_d, a pair's common real part above). Every sign change between
// neighbouring speeds of the tracked sweep is refined by Brent's method (analysis/roots.hpp) on
// the mode continued from the bracket's left end; both directions, each crossing.
#pragma once

#include "bikedyn/analysis/roots.hpp"
#include "bikedyn/analysis/speed_sweep.hpp"
#include "bikedyn/vehicles/bicycle/bicycle_modes.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

namespace bikedyn {

constexpr int kWobbleMode = 4;  // and kWobbleMode + 1: the wobble's two roots

// The modes whose stability the analysis follows, with their roots' mode indices.
struct StabilityModeInfo {
  const char* name;
  int first, count;  // roots first .. first + count - 1
};
inline const std::array<StabilityModeInfo, 3>& stability_modes() {
  static const std::array<StabilityModeInfo, 3> m{{{"weave", kWeaveMode, 2},
                                                   {"wobble", kWobbleMode, 2},
                                                   {"capsize", kCapsizeMode, 1}}};
  return m;
}

// The largest real part of a mode's roots in a tracked spectrum (positive: unstable).
inline double mode_real_part(const ModeSpectrum& s, const StabilityModeInfo& m) {
  double r = s.values[m.first].real();
  for (int i = 1; i < m.count; ++i) r = std::max(r, s.values[m.first + i].real());
  return r;
}

// One crossing of a mode's real part through zero.
struct StabilityCrossing {
  std::string mode;          // weave, wobble, capsize
  double v = 0;              // [m/s], converged by Brent's method
  int direction = 0;         // +1: becomes unstable with rising speed, -1: becomes stable
  double v_left = 0, v_right = 0;  // the bracket on the sweep's grid
  double real_left = 0, real_right = 0;  // the mode's real part there
  std::complex<double> root; // the mode's root with the largest real part at v (imaginary part >= 0)
  int evaluations = 0;       // linearisations spent on this crossing
};

struct MotorcycleModeSeed {
  BicycleModeSeed modes;       // the bicycle's seed, its tyre modes renamed, the wobble at kWobbleMode
  double wobble_share = 0;     // share of steer and front-tyre slip in the wobble's eigenvector
  double next_share = 0;       // the same for the next lateral tyre oscillation (0 if none)
  double bicycle_wobble_frequency = 0;  // |Im| of what the bicycle's rule names the wobble [rad/s]
};

struct MotorcycleSweep {
  MotorcycleModeSeed seed;
  std::vector<double> speeds;            // ascending
  std::vector<ModeSpectrum> spectra;     // tracked: root i is mode i at every speed
  std::vector<BicycleEigen> points;      // labelled, aligned with speeds
  std::vector<StabilityCrossing> crossings;  // by speed
  ModeTrackingStats stats;               // the seed's and the sweep's continuation
  int crossing_evaluations = 0;
};

inline std::complex<double> wobble_root(const BicycleEigen& e) { return e.modes.at(kWobbleMode).value; }

namespace detail {

inline ModeTrackingOptions motorcycle_speed_tracking_options() {
  ModeTrackingOptions o = speed_tracking_options();
  o.max_step = 0.5;  // [m/s]; halved wherever a match is in doubt
  return o;
}

// Share of the motion in the states `selected` of root k, in the displacement-like sizes of
// amplitude() (bicycle_modes.hpp).
template <class Selects>
double motion_share(const ModeSpectrum& s, int k, const std::vector<std::string>& names, double w, double rR,
                    double rF, Selects&& selected) {
  double part = 0, total = 0;
  for (int i = 0; i < s.size(); ++i) {
    const double a = amplitude(names[i], s.vectors(i, k), s.values[k], w, rR, rF);
    total += a;
    if (selected(names[i])) part += a;
  }
  return total > 0 ? part / total : 0.0;
}

inline bool steer_or_front_slip(const std::string& n) { return n == "delta" || n == "delta_rate" || n == "alphaF"; }

// Names the tyre modes of a bicycle seed for the motorcycle: the wobble (see the top of the
// file) moved to kWobbleMode, kWobbleMode + 1, the other lateral tyre modes as the bicycle names
// them. Throws if the seed has no lateral tyre oscillation.
inline MotorcycleModeSeed motorcycle_seed_of(BicycleModeSeed seed, const std::vector<std::string>& names, double w,
                                            double rR, double rF) {
  ModeSpectrum& s = seed.spectrum;
  const int n = s.size();
  MotorcycleModeSeed out;
  int best = -1;
  double best_share = -1, next_share = 0;
  for (int k = 4; k < n; ++k) {
    if (s.block[k] != 0 || s.values[k].imag() <= 0 || seed.labels[k] == "rider lean") continue;
    if (seed.labels[k] == "wobble") out.bicycle_wobble_frequency = s.values[k].imag();
    const double sh = motion_share(s, k, names, w, rR, rF, steer_or_front_slip);
    if (sh > best_share) {
      next_share = std::max(next_share, best_share);
      best_share = sh;
      best = k;
    } else {
      next_share = std::max(next_share, sh);
    }
  }
  if (best < 0)
    throw std::runtime_error(fmt::format(
        "motorcycle modes: at the seed speed {} m/s no lateral tyre mode is an oscillation, so there is no wobble to "
        "follow; expected a steer oscillation on the front tyre's lateral flexibility (check the front tyre's "
        "cornering stiffness and relaxation length)",
        seed.speed));
  int partner = -1;
  for (int k = 4; k < n; ++k)
    if (k != best && s.block[k] == 0 && s.values[k] == std::conj(s.values[best])) partner = k;
  if (partner < 0) throw std::logic_error("motorcycle modes: the wobble's conjugate is missing from the seed");
  // The bicycle's four keep 0..3; the wobble (positive imaginary part first) 4, 5; the rest
  // keep their order.
  std::vector<int> order{0, 1, 2, 3, best, partner};
  for (int k = 4; k < n; ++k)
    if (k != best && k != partner) order.push_back(k);
  std::vector<std::string> labels, blocks;
  for (int k : order) {
    blocks.push_back(seed.blocks[k]);
    std::string l = seed.labels[k];
    if (k == best || k == partner) l = "wobble";
    else if (l == "wobble") l = "tyre lateral";  // the bicycle's rule's choice, here the other oscillation
    labels.push_back(l);
  }
  s = permuted(s, order);
  seed.labels = labels;
  seed.blocks = blocks;
  seed.group = groups_of(seed.labels);
  out.modes = std::move(seed);
  out.wobble_share = best_share;
  out.next_share = next_share;
  return out;
}

}  // namespace detail

// The seed of the motorcycle's labels: the bicycle's (bicycle_mode_seed) with the wobble named
// as above. The spectrum's state names are those of the bicycle's blocks.
template <class Model>
MotorcycleModeSeed motorcycle_mode_seed(const OdeSystem<Model>& sys) {
  const auto& p = sys.parameters();
  BicycleModeSeed seed = bicycle_mode_seed(sys);
  // The spectrum's coordinates: the lateral block's states, then the in-plane block's
  // (detail::BicycleSpectra checks that they are all of the linearisation's).
  const std::vector<std::string> names = seed.names;
  if (static_cast<int>(names.size()) != seed.spectrum.size())
    throw std::logic_error("motorcycle modes: the spectrum of " + std::string(Model::kName) + " has " +
                           std::to_string(seed.spectrum.size()) + " roots, the bicycle's blocks name " +
                           std::to_string(names.size()) + " states");
  return detail::motorcycle_seed_of(std::move(seed), names, p[Model::P::w], p[Model::P::rR], p[Model::P::rF]);
}

// The labelled eigenvalues at every speed (ascending, > 0), continued from the seed, and (with
// find_crossings) every stability crossing of weave, wobble and capsize inside them. A speed
// without an upright steady state (a wheel leaving the road: drag above the mass centre unloads
// the front wheel) is an error naming it and the wheel loads at the last speed solved.
template <class Model>
MotorcycleSweep motorcycle_eigen_sweep(OdeSystem<Model>& sys, const std::vector<double>& speeds,
                                       bool find_crossings = true, double vtol = 1e-10) {
  if (speeds.empty()) throw std::invalid_argument("motorcycle modes: no speeds to sweep");
  for (std::size_t i = 0; i < speeds.size(); ++i) {
    if (!(speeds[i] > 0) || !std::isfinite(speeds[i]))
      throw std::invalid_argument(fmt::format("motorcycle modes: speed {} m/s: upright steady states need a finite "
                                              "v > 0", speeds[i]));
    if (i > 0 && !(speeds[i] > speeds[i - 1]))
      throw std::invalid_argument(fmt::format("motorcycle modes: speeds must ascend ({} m/s follows {} m/s)", speeds[i],
                                              speeds[i - 1]));
  }
  MotorcycleSweep out;
  out.seed = motorcycle_mode_seed(sys);
  out.speeds = speeds;
  const BicycleModeSeed& seed = out.seed.modes;
  detail::BicycleSpectra<Model> spectra(sys);
  double last_ok = -1;
  auto no_steady_state = [&](double v, const std::string& why) {
    std::string loads;
    if (last_ok > 0 && (v - seed.speed) * (last_ok - seed.speed) >= 0) {
      OdeSystem<Model> probe(sys.parameters());
      const SteadyState st = upright_steady_state(probe, last_ok);
      Eigen::Matrix<double, Model::kNoutputs, 1> y;
      if (probe.outputs(0.0, st.x.data(), y.data()) == 0)
        loads = fmt::format("; at {:.6g} m/s, the nearest speed solved, the wheel loads are rear {:.1f} N, front {:.1f} N{}",
                            last_ok, y[Model::Out::FzR], y[Model::Out::FzF],
                            std::min(y[Model::Out::FzR], y[Model::Out::FzF]) <
                                    0.1 * std::max(y[Model::Out::FzR], y[Model::Out::FzF])
                                ? ": a wheel is leaving the road (drag acting above the mass centre unloads the front "
                                  "wheel, lift both); expected a speed range where both wheels carry load"
                                : "");
    }
    return std::runtime_error(fmt::format("motorcycle modes: no upright steady state at v = {:.6g} m/s ({}){}", v, why, loads));
  };
  const SpectrumFunction f = [&](double v) {
    try {
      ModeSpectrum s = spectra(v);
      if (!s.values.allFinite() || !s.vectors.allFinite())
        throw std::runtime_error(fmt::format("motorcycle modes: an eigenvalue or eigenvector at v = {} m/s is not finite", v));
      last_ok = v;  // continuation moves away from the seed: the last success is the nearest one
      return s;
    } catch (const std::runtime_error& e) {
      const std::string what = e.what();
      if (what.rfind("steady state", 0) == 0) throw no_steady_state(v, what);
      throw;
    }
  };
  out.stats = seed.stats;
  out.spectra = track_over(f, seed.spectrum, speeds, seed.group, detail::motorcycle_speed_tracking_options(), &out.stats);
  for (const auto& s : out.spectra) out.points.push_back(detail::labelled(s, seed));
  if (!find_crossings) return out;
  const ModeTrackingOptions opts = detail::motorcycle_speed_tracking_options();
  for (const auto& m : stability_modes()) {
    for (std::size_t k = 0; k + 1 < speeds.size(); ++k) {
      const double a = mode_real_part(out.spectra[k], m), b = mode_real_part(out.spectra[k + 1], m);
      // A zero at a grid speed counts once: in the interval it ends.
      const bool rises = a < 0 && b >= 0, falls = a > 0 && b <= 0;
      if (!rises && !falls) continue;
      StabilityCrossing c;
      c.mode = m.name;
      c.direction = rises ? +1 : -1;
      c.v_left = speeds[k];
      c.v_right = speeds[k + 1];
      c.real_left = a;
      c.real_right = b;
      ModeTrack left;
      left.current = out.spectra[k];
      ModeTrackingStats st;
      auto value = [&](double v) { return mode_real_part(continue_track(f, left, v, seed.group, opts, &st).current, m); };
      c.v = brent_root(value, speeds[k], speeds[k + 1], vtol).x;
      const ModeSpectrum at = continue_track(f, left, c.v, seed.group, opts, &st).current;
      c.root = at.values[m.first];
      for (int i = 1; i < m.count; ++i)
        if (at.values[m.first + i].real() > c.root.real()) c.root = at.values[m.first + i];
      c.root = {c.root.real(), std::fabs(c.root.imag())};
      c.evaluations = st.evaluations;
      out.crossing_evaluations += st.evaluations;
      out.crossings.push_back(c);
    }
  }
  std::sort(out.crossings.begin(), out.crossings.end(),
            [](const StabilityCrossing& x, const StabilityCrossing& y) { return x.v < y.v; });
  return out;
}

// The labelled modes as curves for the CSV: weave (two roots), wobble (two roots), capsize,
// castering, every root in the upper half-plane.
inline std::vector<ModeCurve> motorcycle_mode_curves(const MotorcycleSweep& sw) {
  std::vector<ModeCurve> c{{"weave1", {}}, {"weave2", {}},  {"wobble1", {}},
                           {"wobble2", {}}, {"capsize", {}}, {"castering", {}}};
  const int idx[] = {kWeaveMode, kWeaveMode + 1, kWobbleMode, kWobbleMode + 1, kCapsizeMode, kCasteringMode};
  for (const auto& s : sw.spectra)
    for (int j = 0; j < 6; ++j) c[j].values.push_back(s.values[idx[j]]);
  return upper_half_plane(c);
}

// The crossings, one line each: mode, v, direction, bracket, the root there.
inline void write_crossings_csv(const std::string& path, const MotorcycleSweep& sw) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw std::runtime_error("cannot write " + path);
  std::fprintf(f, "mode,v,direction,v_left,v_right,real_left,real_right,root_real,root_imag\n");
  for (const auto& c : sw.crossings)
    std::fprintf(f, "%s,%.17g,%s,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", c.mode.c_str(), c.v,
                 c.direction > 0 ? "unstable" : "stable", c.v_left, c.v_right, c.real_left, c.real_right,
                 c.root.real(), c.root.imag());
  if (std::fclose(f) != 0) throw std::runtime_error("error writing " + path);
}

}  // namespace bikedyn
