// Eigenvalues of the tyred bicycle about upright straight running, every one labelled by
// mode, and its characteristic speeds.
//
// By mirror symmetry the linearisation splits exactly into a lateral block (roll, steer,
// lateral velocity, roll/yaw/steer rates, relaxed slip angles) and an in-plane block
// (height, pitch, forward and vertical velocity, pitch rate, wheel spins, relaxed
// longitudinal slips). Four lateral roots are the bicycle's own modes, labelled as in the
// benchmark (Meijaard et al. 2007, section 5): weave (the pair that merges into an
// oscillation at v_d), capsize and castering. The others come from the tyres.
//
// Labels come from continuation (analysis/mode_tracking.hpp), not from the order of the
// roots: a tyre mode may be slower than castering (relaxation length 0.02 m above 8 m/s,
// the Fisher bicycle on the default tyres above 9.8 m/s), so "the four slowest" is not a
// definition. The labels are assigned once, at a seed speed, where they are known:
//   1. the tyres are stiffened (every stiffness times f, relaxation lengths over f) until
//      the four slowest lateral roots stand a factor kSeedSeparation below the fifth;
//      there the tyred bicycle is the no-slip benchmark bicycle to O(1/f) (README,
//      "Stiff-tyre limit") and the four are weave, capsize and castering, told apart as the
//      benchmark's are;
//   2. the tyres are softened back to the actual ones by continuation in log10(f);
//   3. the tyres' own modes are named by their eigenvectors there (the steer-dominated
//      oscillation is the wobble), the in-plane modes by the motion that dominates them;
// then every root is followed in speed from the seed to every speed asked for.
#pragma once

#include "bikedyn/analysis/mode_tracking.hpp"
#include "bikedyn/vehicles/bicycle/bicycle.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <map>
#include <optional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace bikedyn {

// Mode indices of the bicycle's own modes in every tracked spectrum.
constexpr int kWeaveMode = 0;  // and kWeaveMode + 1: the weave has two roots
constexpr int kCapsizeMode = 2;
constexpr int kCasteringMode = 3;

struct LabelledEigenvalue {
  std::string label;  // weave, capsize, castering, wobble, tyre lateral, lateral relaxation, bounce, ...
  std::string block;  // "lateral" or "in-plane"
  std::complex<double> value;
  int mode = -1;      // the tracked mode: the same index is the same root at every speed
};

struct BicycleEigen {
  double v = 0;
  double steady_residual = 0;
  double block_coupling = 0;  // largest lateral/in-plane coupling entry (0 by symmetry)
  std::vector<LabelledEigenvalue> modes;  // every root, in mode order
  // The bicycle modes: weave has two values (a complex pair, or two reals below v_d).
  std::complex<double> weave[2];
  // Real roots, or one oscillatory pair (conjugates) where they merge, at low speed with each
  // other (the Crescendo) or at high speed each with a tyre mode.
  std::complex<double> capsize, castering;
  bool weave_oscillatory() const { return weave[0].imag() != 0.0; }
  double weave_real() const { return std::max(weave[0].real(), weave[1].real()); }
  double max_real_bicycle() const {
    return std::max({weave[0].real(), weave[1].real(), capsize.real(), castering.real()});
  }
};

inline const std::vector<std::string>& lateral_states() {
  static const std::vector<std::string> s{"rot_x", "delta", "vy", "wx", "wz", "delta_rate", "alphaR", "alphaF"};
  return s;
}
// The rider's lean (motorcycle_rider), lateral too; the spectra take them where a model has them.
inline const std::vector<std::string>& rider_lean_states() {
  static const std::vector<std::string> s{"phiL", "phiL_rate"};
  return s;
}
inline const std::vector<std::string>& in_plane_states() {
  static const std::vector<std::string> s{"z", "rot_y", "vx", "vz", "wy", "omegaR", "omegaF", "kappaR", "kappaF"};
  return s;
}

// Where and how the labels were assigned.
struct BicycleModeSeed {
  double speed = 0;        // the seed speed [m/s]
  double stiffness = 1;    // the stiffness factor f at which the bicycle's four roots stood apart
  ModeSpectrum spectrum;   // at the seed speed on the actual tyres; root i is mode i
  std::vector<std::string> labels, blocks;
  std::vector<int> group;  // modes with one label form one group
  std::vector<std::string> names;  // the spectrum's coordinates (BicycleSpectra::names)
  ModeTrackingStats stats; // of the seed: stiffened spectra and the continuation in stiffness
};

namespace detail {

constexpr double kSeedSpeeds[] = {5.0, 4.0, 6.0, 3.0, 7.0, 8.0, 2.0, 9.0, 10.0, 1.0};  // tried in turn [m/s]
constexpr double kSeedMaxLogStiffness = 4.0;  // stiffen by at most 1e4
constexpr double kSeedSeparation = 10.0;      // |lambda_5| / |lambda_4| of the stiffened lateral block

inline ModeTrackingOptions speed_tracking_options() {
  ModeTrackingOptions o;
  o.max_step = 0.25;  // [m/s]
  o.min_step = 1e-6;
  return o;
}
inline ModeTrackingOptions stiffness_tracking_options() {
  ModeTrackingOptions o;
  o.max_step = 0.25;  // decades of stiffness
  o.min_step = 1e-6;
  return o;
}

// Displacement-like size of each eigenvector component (rates divided by |lambda|,
// angles times a length where they move a wheel), to say which motion dominates a mode.
inline double amplitude(const std::string& n, std::complex<double> c, std::complex<double> lam, double w,
                        double rR, double rF) {
  const double a = std::abs(c), l = std::max(std::abs(lam), 1e-9);
  if (n == "z" || n == "y") return a;
  if (n == "rot_x" || n == "rot_y" || n == "delta" || n == "rot_z") return a * w;
  if (n == "vx" || n == "vy" || n == "vz") return a / l;
  if (n == "wx" || n == "wy" || n == "wz" || n == "delta_rate" || n == "phiL_rate") return a * w / l;
  if (n == "omegaR") return a * rR / l;
  if (n == "omegaF") return a * rF / l;
  return a * w;  // relaxed slips (angles)
}

// The spectrum of the linearisation at speed v: the lateral block (block 0, coordinates
// first) and the in-plane block (block 1), with aux = {steady-state residual, largest
// coupling entry between the blocks}.
template <class Model>
class BicycleSpectra {
 public:
  explicit BicycleSpectra(OdeSystem<Model>& sys) : sys_(sys) {}

  ModeSpectrum operator()(double v) {
    const SteadyState st = upright_steady_state(sys_, v);
    const LinearModel lm = linearize_upright(sys_, st);
    if (names_.empty()) index_blocks(lm);
    const int nl = static_cast<int>(lateral_.size()), np = static_cast<int>(in_plane_.size());
    Eigen::MatrixXd L(nl, nl), P(np, np);
    for (int r = 0; r < nl; ++r)
      for (int c = 0; c < nl; ++c) L(r, c) = lm.A(lateral_[r], lateral_[c]);
    for (int r = 0; r < np; ++r)
      for (int c = 0; c < np; ++c) P(r, c) = lm.A(in_plane_[r], in_plane_[c]);
    double coupling = 0;
    for (int a : lateral_)
      for (int b : in_plane_) coupling = std::max({coupling, std::fabs(lm.A(a, b)), std::fabs(lm.A(b, a))});
    ModeSpectrum s = block_spectrum(v, {L, P});
    s.aux = {st.residual, coupling};
    return s;
  }
  // Names of the spectrum's coordinates: the lateral block's, then the in-plane block's.
  const std::vector<std::string>& names() const { return names_; }

 private:
  // The linearisation's state names are fixed by the model: resolved once.
  void index_blocks(const LinearModel& lm) {
    for (const auto* list : {&lateral_states(), &rider_lean_states(), &in_plane_states()})
      for (const auto& n : *list)
        for (std::size_t i = 0; i < lm.states.size(); ++i)
          if (lm.states[i] == n) {
            (list != &in_plane_states() ? lateral_ : in_plane_).push_back(static_cast<int>(i));
            names_.push_back(n);
          }
    if (names_.size() != lm.states.size())
      throw std::logic_error("bicycle modes: the linearisation of " + std::string(Model::kName) + " has " +
                             std::to_string(lm.states.size()) + " states, the lateral and in-plane lists name " +
                             std::to_string(names_.size()) + " of them");
  }
  OdeSystem<Model>& sys_;
  std::vector<int> lateral_, in_plane_;
  std::vector<std::string> names_;
};

// Orders a stiffened spectrum as weave, weave, capsize, castering, the other lateral roots
// by |lambda|, the in-plane roots; nothing if the four slowest lateral roots do not stand
// apart or are not a benchmark bicycle's. Within a mode a complex pair lists the root with
// positive imaginary part first and two real roots the larger first, as the tracking does.
inline std::optional<std::vector<int>> bicycle_order(const ModeSpectrum& s) {
  std::vector<int> lat, ip;
  for (int i = 0; i < s.size(); ++i) (s.block[i] == 0 ? lat : ip).push_back(i);
  if (lat.size() < 5) return std::nullopt;
  std::stable_sort(lat.begin(), lat.end(), [&](int a, int b) { return std::abs(s.values[a]) < std::abs(s.values[b]); });
  if (!(std::abs(s.values[lat[4]]) >= kSeedSeparation * std::abs(s.values[lat[3]]))) return std::nullopt;
  std::vector<int> pairs, reals;  // pairs: the member with positive imaginary part
  for (int k = 0; k < 4; ++k) {
    const auto z = s.values[lat[k]];
    if (z.imag() > 0) pairs.push_back(lat[k]);
    else if (z.imag() == 0) reals.push_back(lat[k]);
  }
  auto by_real = [&](int a, int b) { return s.values[a].real() > s.values[b].real(); };
  std::sort(reals.begin(), reals.end(), by_real);
  std::sort(pairs.begin(), pairs.end(), by_real);
  auto conj_of = [&](int k) {
    for (int j : lat)
      if (j != k && s.values[j] == std::conj(s.values[k])) return j;
    return -1;
  };
  std::vector<int> four;
  if (pairs.size() == 1 && reals.size() == 2) {
    // The weave below v_d (two positive real roots, the inverted pendulum) with capsize and
    // castering merged (the Crescendo at low speed), or the usual weave pair.
    if (s.values[reals[1]].real() > 0 && s.values[reals[1]].real() > s.values[pairs[0]].real())
      four = {reals[0], reals[1], pairs[0], conj_of(pairs[0])};
    else
      four = {pairs[0], conj_of(pairs[0]), reals[0], reals[1]};
  } else if (reals.size() == 4) {
    four = {reals[0], reals[1], reals[2], reals[3]};
  } else if (pairs.size() == 2) {
    four = {pairs[0], conj_of(pairs[0]), pairs[1], conj_of(pairs[1])};
  } else {
    return std::nullopt;
  }
  if (std::find(four.begin(), four.end(), -1) != four.end()) return std::nullopt;
  std::vector<int> order = four;
  for (std::size_t k = 4; k < lat.size(); ++k) order.push_back(lat[k]);
  for (int i : ip) order.push_back(i);
  return order;
}

// Names the tyres' lateral modes and the in-plane modes of a seed spectrum by their
// eigenvectors; the bicycle's four keep theirs.
inline void name_other_modes(BicycleModeSeed& seed, const std::vector<std::string>& names, double w, double rR,
                             double rF) {
  const ModeSpectrum& s = seed.spectrum;
  const int n = s.size();
  auto share = [&](int k, auto&& selects) {
    double part = 0, total = 0;
    for (int i = 0; i < n; ++i) {
      const double a = amplitude(names[i], s.vectors(i, k), s.values[k], w, rR, rF);
      total += a;
      if (selects(names[i])) part += a;
    }
    return total > 0 ? part / total : 0.0;
  };
  auto partner = [&](int k) {
    for (int j = 0; j < n; ++j)
      if (j != k && s.block[j] == s.block[k] && s.values[k].imag() != 0 && s.values[j] == std::conj(s.values[k]))
        return j;
    return -1;
  };
  // Lateral, with a leaning rider (motorcycle_rider): the mode with the largest share of the
  // rider's lean (an oscillatory pair, or the two real roots of an overdamped one) is the
  // rider lean. It exists only by the rider's spring: stiffened with the tyres at the seed, it
  // is one of the fast modes there, and is named, as the tyres' are, by its eigenvector on the
  // actual machine. (Naming it on a stiff rider and continuing in the rider's stiffness instead
  // would not do: coming down from the stiff limit its root passes the two lateral tyre
  // oscillations of the benchmark bicycle in avoided crossings, and the continued branch ends as
  // the faster tyre oscillation, 66 rad/s at 5 m/s, not as the mode of mostly lean at 21 rad/s.)
  std::vector<int> rider;
  if (std::find(names.begin(), names.end(), "phiL") != names.end()) {
    auto lean = [](const std::string& nm) { return nm == "phiL" || nm == "phiL_rate"; };
    int best = -1;
    double best_share = -1;
    for (int k = 4; k < n; ++k) {
      if (s.block[k] != 0 || s.values[k].imag() < 0) continue;
      const double sh = share(k, lean);
      if (sh > best_share) {
        best_share = sh;
        best = k;
      }
    }
    if (best >= 0 && s.values[best].imag() > 0) {
      rider = {best, partner(best)};
    } else if (best >= 0) {
      int second = -1;
      double second_share = -1;
      for (int k = 4; k < n; ++k) {
        if (k == best || s.block[k] != 0 || s.values[k].imag() != 0) continue;
        const double sh = share(k, lean);
        if (sh > second_share) {
          second_share = sh;
          second = k;
        }
      }
      rider = {best};
      if (second >= 0) rider.push_back(second);
    }
  }
  auto is_rider = [&](int k) { return std::find(rider.begin(), rider.end(), k) != rider.end(); };
  // Lateral: the steer-dominated oscillation is the wobble.
  int wobble = -1;
  double wobble_share = -1;
  for (int k = 4; k < n; ++k) {
    if (s.block[k] != 0 || s.values[k].imag() <= 0 || is_rider(k)) continue;
    const double sh = share(k, [](const std::string& nm) { return nm == "delta" || nm == "delta_rate"; });
    if (sh > wobble_share) {
      wobble_share = sh;
      wobble = k;
    }
  }
  for (int k = 4; k < n; ++k) {
    if (s.block[k] != 0) continue;
    const bool is_wobble = wobble >= 0 && (k == wobble || k == partner(wobble));
    seed.labels[k] = is_rider(k)                ? "rider lean"
                     : s.values[k].imag() == 0 ? "lateral relaxation"
                     : is_wobble               ? "wobble"
                                               : "tyre lateral";
  }
  // In-plane: the dominant motion (a pair by its member with positive imaginary part).
  double scale = 0;
  for (int k = 0; k < n; ++k)
    if (s.block[k] == 1) scale = std::max(scale, std::abs(s.values[k]));
  for (int k = 0; k < n; ++k) {
    if (s.block[k] != 1) continue;
    const int j = s.values[k].imag() < 0 ? partner(k) : k;
    std::string label;
    if (std::abs(s.values[j]) < 1e-9 * std::max(1.0, scale)) {
      label = "forward speed (neutral)";
    } else {
      double vert = 0, pitch = 0, rear = 0, front = 0, surge = 0;
      for (int i = 0; i < n; ++i) {
        const auto& nm = names[i];
        const double a = amplitude(nm, s.vectors(i, j), s.values[j], w, rR, rF);
        if (nm == "z" || nm == "vz") vert += a;
        else if (nm == "rot_y" || nm == "wy") pitch += a;
        else if (nm == "omegaR" || nm == "kappaR") rear += a;
        else if (nm == "omegaF" || nm == "kappaF") front += a;
        else if (nm == "vx") surge += a;
      }
      const double m = std::max({vert, pitch, rear, front, surge});
      label = m == vert ? "bounce" : m == pitch ? "pitch" : m == rear ? "rear wheel spin" : m == front ? "front wheel spin" : "surge";
    }
    seed.labels[k] = label;
  }
}

inline std::vector<int> groups_of(const std::vector<std::string>& labels) {
  std::map<std::string, int> id;
  std::vector<int> g;
  for (const auto& l : labels) g.push_back(id.emplace(l, static_cast<int>(id.size())).first->second);
  return g;
}

inline BicycleEigen labelled(const ModeSpectrum& s, const BicycleModeSeed& seed) {
  BicycleEigen e;
  e.v = s.s;
  e.steady_residual = s.aux.at(0);
  e.block_coupling = s.aux.at(1);
  e.weave[0] = s.values[kWeaveMode];
  e.weave[1] = s.values[kWeaveMode + 1];
  e.capsize = s.values[kCapsizeMode];
  e.castering = s.values[kCasteringMode];
  for (int i = 0; i < s.size(); ++i) e.modes.push_back({seed.labels[i], seed.blocks[i], s.values[i], i});
  return e;
}

}  // namespace detail

// The labels of the tyred bicycle's modes at a seed speed (see the top of this file).
// Throws if at no seed speed the stiffened bicycle's four slowest lateral roots stand apart
// as a benchmark bicycle's weave, capsize and castering.
template <class Model>
BicycleModeSeed bicycle_mode_seed(const OdeSystem<Model>& sys) {
  using Params = typename OdeSystem<Model>::Params;
  const Params base = sys.parameters();
  OdeSystem<Model> stiff(base);
  detail::BicycleSpectra<Model> spectra(stiff);
  BicycleModeSeed seed;
  auto at_stiffness = [&](double v, double log_f) {
    Params p = base;
    if (log_f != 0.0) stiffen_model_parameters<Model>(p, std::pow(10.0, log_f));
    stiff.set_parameters(p);
    return spectra(v);
  };
  bool found = false;
  double log_f = 0;
  for (double v0 : detail::kSeedSpeeds) {
    for (log_f = 0; log_f <= detail::kSeedMaxLogStiffness; log_f += 1.0) {
      const ModeSpectrum s = at_stiffness(v0, log_f);
      ++seed.stats.evaluations;
      if (const auto order = detail::bicycle_order(s)) {
        seed.spectrum = permuted(s, *order);
        seed.speed = v0;
        found = true;
        break;
      }
    }
    if (found) break;
  }
  if (!found)
    throw std::runtime_error(
        "bicycle modes: at no seed speed (1 to 10 m/s) do the four slowest lateral roots of the bicycle on tyres "
        "stiffened up to 1e4 times stand apart as a bicycle's weave, capsize and castering");
  seed.stiffness = std::pow(10.0, log_f);
  const int n = seed.spectrum.size();
  seed.labels.assign(n, "");
  seed.blocks.resize(n);
  for (int i = 0; i < n; ++i) seed.blocks[i] = seed.spectrum.block[i] == 0 ? "lateral" : "in-plane";
  seed.labels[kWeaveMode] = seed.labels[kWeaveMode + 1] = "weave";
  seed.labels[kCapsizeMode] = "capsize";
  seed.labels[kCasteringMode] = "castering";
  if (log_f > 0) {
    // Back to the actual tyres. The tyres' modes are one group until they are named.
    std::vector<std::string> provisional = seed.labels;
    for (int i = 4; i < n; ++i) provisional[i] = seed.spectrum.block[i] == 0 ? "tyre" : "in-plane";
    const double v0 = seed.speed;
    const SpectrumFunction f = [&](double t) { return at_stiffness(v0, t); };
    ModeTrack t;
    t.current = seed.spectrum;
    t.current.s = log_f;
    t = continue_track(f, std::move(t), 0.0, detail::groups_of(provisional), detail::stiffness_tracking_options(),
                       &seed.stats);
    seed.spectrum = std::move(t.current);
  }
  seed.spectrum.s = seed.speed;
  const auto& p = base;
  detail::name_other_modes(seed, spectra.names(), p[Model::P::w], p[Model::P::rR], p[Model::P::rF]);
  seed.group = detail::groups_of(seed.labels);
  seed.names = spectra.names();
  return seed;
}

// Every eigenvalue at each speed (any order, all > 0), labelled by continuation from the
// seed.
template <class Model>
std::vector<BicycleEigen> bicycle_eigen_sweep(OdeSystem<Model>& sys, const std::vector<double>& speeds,
                                              ModeTrackingStats* stats = nullptr) {
  for (double v : speeds)
    if (!(v > 0))
      throw std::invalid_argument("bicycle modes: speed " + std::to_string(v) +
                                  " m/s: upright steady states need v > 0 (the slip of a wheel at rest is not defined "
                                  "by relaxation alone)");
  const BicycleModeSeed seed = bicycle_mode_seed(sys);
  detail::BicycleSpectra<Model> spectra(sys);
  const SpectrumFunction f = [&](double v) { return spectra(v); };
  ModeTrackingStats local = seed.stats;
  const auto tracked = track_over(f, seed.spectrum, speeds, seed.group, detail::speed_tracking_options(), &local);
  if (stats) *stats = local;
  std::vector<BicycleEigen> out;
  for (const auto& s : tracked) out.push_back(detail::labelled(s, seed));
  return out;
}

// One speed (a sweep of one).
template <class Model>
BicycleEigen bicycle_eigen(OdeSystem<Model>& sys, double v) {
  return bicycle_eigen_sweep(sys, {v}).front();
}

// A characteristic speed found in a scanned range, or the plain fact that it does not exist
// there: never NaN. Reading the value of one that does not exist throws, naming the range;
// the implicit conversion lets a found speed read as a number.
class CharacteristicSpeed {
 public:
  CharacteristicSpeed() = default;
  CharacteristicSpeed(std::string name, double v_min, double v_max, std::optional<double> v)
      : name_(std::move(name)), v_min_(v_min), v_max_(v_max), v_(v) {}
  bool exists() const { return v_.has_value(); }
  double value() const {
    if (!v_) throw std::logic_error(name_ + " " + describe());
    return *v_;
  }
  operator double() const { return value(); }  // NOLINT(google-explicit-constructor)
  double v_min() const { return v_min_; }
  double v_max() const { return v_max_; }
  // "4.330481963259 m/s", or "does not exist in [0.25, 10] m/s".
  std::string describe(int digits = 12) const {
    return v_ ? fmt::format("{:.{}f} m/s", *v_, digits) : fmt::format("does not exist in [{}, {}] m/s", v_min_, v_max_);
  }

 private:
  std::string name_ = "characteristic speed";
  double v_min_ = 0, v_max_ = 0;
  std::optional<double> v_;
};
inline std::ostream& operator<<(std::ostream& os, const CharacteristicSpeed& c) { return os << c.describe(); }

struct CharacteristicSpeeds {
  CharacteristicSpeed weave;    // v_w: the tracked weave's real part falls through zero (oscillatory)
  CharacteristicSpeed capsize;  // v_c: the tracked capsize root rises through zero (real)
  int evaluations = 0;          // linearisations, the seed's included
  ModeTrackingStats tracking;
  bool self_stable() const { return weave.exists() && capsize.exists() && weave.value() < capsize.value(); }
};

// Locates v_w and v_c in [v_min, v_max] (speeds > 0 only) by Brent's method on the tracked
// modes' real parts, bracketed by a tracked scan in steps of dv.
template <class Model>
CharacteristicSpeeds characteristic_speeds(OdeSystem<Model>& sim, double v_min, double v_max, double dv,
                                           double vtol = 1e-12) {
  if (!(dv > 0) || !(v_max > v_min) || !(v_max > 0))
    throw std::invalid_argument("characteristic_speeds: need v_min < v_max, v_max > 0 and dv > 0");
  std::vector<double> grid;
  const int n = static_cast<int>(std::floor((v_max - v_min) / dv + 1e-9));
  for (int k = 0; k <= n; ++k)
    if (v_min + k * dv > 0) grid.push_back(v_min + k * dv);
  if (grid.empty() || grid.back() < v_max - 1e-9 * dv) grid.push_back(v_max);
  const BicycleModeSeed seed = bicycle_mode_seed(sim);
  detail::BicycleSpectra<Model> spectra(sim);
  const SpectrumFunction f = [&](double v) { return spectra(v); };
  const ModeTrackingOptions opts = detail::speed_tracking_options();
  CharacteristicSpeeds cs;
  cs.tracking = seed.stats;
  const auto sweep = track_over(f, seed.spectrum, grid, seed.group, opts, &cs.tracking);
  const auto weave = first_sign_change(
      f, sweep, [](const ModeSpectrum& s) { return std::max(s.values[kWeaveMode].real(), s.values[kWeaveMode + 1].real()); },
      [](const ModeSpectrum& s) { return s.values[kWeaveMode].imag() != 0.0; }, -1, seed.group, vtol, opts, &cs.tracking);
  const auto capsize = first_sign_change(
      f, sweep, [](const ModeSpectrum& s) { return s.values[kCapsizeMode].real(); },
      [](const ModeSpectrum& s) { return s.values[kCapsizeMode].imag() == 0.0; }, +1, seed.group, vtol, opts,
      &cs.tracking);
  cs.weave = CharacteristicSpeed("weave speed v_w", grid.front(), grid.back(), weave);
  cs.capsize = CharacteristicSpeed("capsize speed v_c", grid.front(), grid.back(), capsize);
  cs.evaluations = cs.tracking.evaluations;
  return cs;
}

// Every root of a sweep, one line each: v, block, tracked mode index, label, real, imag.
inline void write_all_modes_csv(const std::string& path, const std::vector<BicycleEigen>& sweep) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw std::runtime_error("cannot write " + path);
  std::fprintf(f, "v,block,mode,label,real,imag\n");
  for (const auto& e : sweep)
    for (const auto& m : e.modes)
      std::fprintf(f, "%.17g,%s,%d,%s,%.17g,%.17g\n", e.v, m.block.c_str(), m.mode, m.label.c_str(), m.value.real(),
                   m.value.imag());
  if (std::fclose(f) != 0) throw std::runtime_error("error writing " + path);
}

}  // namespace bikedyn
