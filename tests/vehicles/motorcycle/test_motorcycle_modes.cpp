// The motorcycle's straight running (vehicles/motorcycle/motorcycle_modes.hpp, issue 12 point
// 3): weave, wobble and capsize followed from 5 to 70 m/s by continuation, and their stability
// crossings by root finding.
//   - No NaN anywhere in the sweep: steady states, eigenvalues, eigenvectors.
//   - Labels continuous: between consecutive speeds no root moves further than the distance to
//     the nearest root of another mode (its partner in a colliding pair aside); and a coarse sweep's labels are a fine sweep's at the
//     same speeds (two different step sequences agree only if neither swapped a label).
//   - Crossings: each one inside a bracket of the sweep's own grid where the mode's real part
//     changes sign, the number of sign changes on the grid equal to the number found, the real
//     part at the crossing zero; the weave and capsize crossings equal the bicycle's own root
//     finder's (characteristic_speeds, analysis/mode_tracking.cpp first_sign_change).
//   - With rho = 0 and its other defaults the motorcycle's labelled eigenvalues are the tyred
//     bicycle's (bicycle_relax run through the same analysis) to round-off.
#include "bikedyn/vehicles/motorcycle/motorcycle_modes.hpp"
#include "vehicles/motorcycle/motorcycle_machine.hpp"

#include "bicycle_relax.hpp"
#include "motorcycle.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <string>
#include <vector>

using namespace bikedyn;
using test::Moto;
using test::MotoSys;
using Bike = models::BicycleRelax;
using BikeSys = OdeSystem<Bike>;

namespace {

// runtime/data/machines/benchmark_round_tyres.txt, the values the README's table is for.
MotoSys::Params round_tyres() {
  MotoSys::Params p = test::motorcycle_as_bicycle_params();
  p[Moto::P::rhoR] = p[Moto::P::rhoF] = 0.0125;
  p[Moto::P::tpR] = p[Moto::P::tpF] = 0.010;
  return p;
}

std::vector<double> grid(double a, double b, double dv) {
  std::vector<double> v;
  const int n = static_cast<int>(std::lround((b - a) / dv));
  for (int k = 0; k <= n; ++k) v.push_back(a + (b - a) * k / n);
  return v;
}

// The test machine's drag lifts its front wheel at 31.2 m/s (the centre of pressure 1.1 m up).
constexpr double kTestMachineMaxSpeed = 30.0;

struct Case {
  const char* name;
  MotoSys::Params p;
  double v_max;
};
std::vector<Case> machines() {
  return {{"benchmark_round_tyres", round_tyres(), 70.0},
          {"motorcycle test machine", test::motorcycle_test_params(), kTestMachineMaxSpeed},
          {"motorcycle defaults (the tyred bicycle)", test::motorcycle_as_bicycle_params(), 70.0}};
}

bool same_mode(const BicycleModeSeed& seed, int i, int j) { return seed.group[i] == seed.group[j]; }

// Roots i and j are a conjugate pair at one of two consecutive speeds: two roots colliding on
// the real axis (a pair forming or splitting), told apart by the tracking's convention, not by
// distance (near the collision they move as the square root of the speed difference).
bool conjugate_at_either(const ModeSpectrum& a, const ModeSpectrum& b, int i, int j) {
  auto conj = [](std::complex<double> x, std::complex<double> y) { return x.imag() != 0.0 && x == std::conj(y); };
  return conj(a.values[i], a.values[j]) || conj(b.values[i], b.values[j]);
}

}  // namespace

TEST(MotorcycleModes, NoNaNAnywhereInTheSweep) {
  for (const auto& c : machines()) {
    MotoSys sys(c.p);
    const MotorcycleSweep sw = motorcycle_eigen_sweep(sys, grid(5.0, c.v_max, 0.05));
    ASSERT_EQ(sw.spectra.size(), sw.speeds.size());
    int bad = 0;
    for (std::size_t k = 0; k < sw.spectra.size(); ++k) {
      const auto& s = sw.spectra[k];
      const bool ok = s.values.allFinite() && s.vectors.allFinite() && std::isfinite(sw.points[k].steady_residual) &&
                      sw.points[k].steady_residual < 1e-10;
      if (!ok && ++bad < 5) ADD_FAILURE() << c.name << ": not finite or not steady at v = " << sw.speeds[k];
    }
    for (const auto& x : sw.crossings) EXPECT_TRUE(std::isfinite(x.v) && std::isfinite(x.root.real()));
    EXPECT_EQ(bad, 0) << c.name;
    EXPECT_EQ(sw.stats.unresolved, 0) << c.name << ": a continuation step stayed unclear at the smallest step";
  }
}

// The largest step of a root between consecutive speeds over its distance to the nearest root
// of another mode (at either speed); where it is.
double largest_relative_step(const std::vector<ModeSpectrum>& spectra, const std::vector<double>& speeds,
                             const BicycleModeSeed& seed, std::string* where) {
  double worst = 0;
  for (std::size_t k = 0; k + 1 < spectra.size(); ++k) {
    const auto &a = spectra[k], &b = spectra[k + 1];
    for (int i = 0; i < a.size(); ++i) {
      double nearest = INFINITY;
      for (int j = 0; j < a.size(); ++j)
        if (a.block[j] == a.block[i] && !same_mode(seed, i, j) && !conjugate_at_either(a, b, i, j))
          nearest = std::min({nearest, std::abs(a.values[i] - a.values[j]), std::abs(b.values[i] - b.values[j])});
      const double step = std::abs(b.values[i] - a.values[i]);
      if (step / nearest > worst) {
        worst = step / nearest;
        *where = seed.labels[i] + " (mode " + std::to_string(i) + ") from v = " + std::to_string(speeds[k]);
      }
    }
  }
  return worst;
}

TEST(MotorcycleModes, LabelsDoNotJumpBetweenConsecutiveSpeeds) {
  for (const auto& c : machines()) {
    MotoSys sys(c.p);
    MotorcycleSweep sw = motorcycle_eigen_sweep(sys, grid(5.0, c.v_max, 0.05), false);
    std::string where;
    const double worst = largest_relative_step(sw.spectra, sw.speeds, sw.seed.modes, &where);
    std::printf("%s: largest root step / distance to another mode's root: %.3f, %s\n", c.name, worst, where.c_str());
    EXPECT_LT(worst, 1.0) << c.name << ": " << where;
    // The check sees a swap: the wobble and the other tyre oscillation exchanged from the speed
    // where they come closest on.
    std::size_t closest = 0;
    double d_min = INFINITY;
    for (std::size_t k = 0; k < sw.spectra.size(); ++k) {
      const double d = std::abs(sw.spectra[k].values[kWobbleMode] - sw.spectra[k].values[kWobbleMode + 2]);
      if (d < d_min) {
        d_min = d;
        closest = k;
      }
    }
    for (std::size_t k = closest + 1; k < sw.spectra.size(); ++k) {
      auto& s = sw.spectra[k];
      for (int i : {0, 1}) std::swap(s.values[kWobbleMode + i], s.values[kWobbleMode + 2 + i]);
    }
    EXPECT_GT(largest_relative_step(sw.spectra, sw.speeds, sw.seed.modes, &where), 1.0)
        << c.name << ": a swap at v = " << sw.speeds[closest] << " went unseen";
  }
}

TEST(MotorcycleModes, CoarseAndFineSweepsGiveTheSameLabels) {
  for (const auto& c : machines()) {
    MotoSys sys(c.p);
    const auto fine_v = grid(5.0, c.v_max, 0.01), coarse_v = grid(5.0, c.v_max, 2.5);
    const MotorcycleSweep fine = motorcycle_eigen_sweep(sys, fine_v, false);
    const MotorcycleSweep coarse = motorcycle_eigen_sweep(sys, coarse_v, false);
    double worst = 0;
    for (std::size_t k = 0; k < coarse_v.size(); ++k) {
      std::size_t j = 0;
      while (std::fabs(fine_v[j] - coarse_v[k]) > 1e-9) ++j;
      for (int i = 0; i < coarse.spectra[k].size(); ++i)
        worst = std::max(worst, std::abs(coarse.spectra[k].values[i] - fine.spectra[j].values[i]) /
                                    (1.0 + std::abs(fine.spectra[j].values[i])));
    }
    EXPECT_LT(worst, 1e-9) << c.name << ": a label differs between steps of 0.01 and 2.5 m/s";
  }
}

TEST(MotorcycleModes, TheWobbleIsASteerOscillationThroughTheRange) {
  // The wobble stays an oscillation at every speed and keeps the larger share of steer and
  // front-tyre slip of the two lateral tyre oscillations (the other one turns real on the way).
  MotoSys sys(round_tyres());
  const MotorcycleSweep sw = motorcycle_eigen_sweep(sys, grid(5.0, 70.0, 0.5), false);
  const auto& seed = sw.seed.modes;
  EXPECT_GT(sw.seed.wobble_share, sw.seed.next_share + 0.1);
  std::vector<std::string> names = lateral_states();
  names.insert(names.end(), in_plane_states().begin(), in_plane_states().end());
  const auto& p = sys.parameters();
  for (std::size_t k = 0; k < sw.spectra.size(); ++k) {
    const auto& s = sw.spectra[k];
    ASSERT_NE(s.values[kWobbleMode].imag(), 0.0) << "the wobble is not an oscillation at v = " << sw.speeds[k];
    EXPECT_EQ(seed.labels[kWobbleMode], "wobble");
    const double share = detail::motion_share(s, kWobbleMode, names, p[Moto::P::w], p[Moto::P::rR], p[Moto::P::rF],
                                              detail::steer_or_front_slip);
    for (int i = 0; i < s.size(); ++i) {
      if (i < 6 || s.block[i] != 0 || s.values[i].imag() == 0.0) continue;
      EXPECT_GT(share, detail::motion_share(s, i, names, p[Moto::P::w], p[Moto::P::rR], p[Moto::P::rF],
                                            detail::steer_or_front_slip))
          << "v = " << sw.speeds[k] << ": " << seed.labels[i] << " (mode " << i << ") is more steer-dominated";
    }
  }
}

TEST(MotorcycleModes, CrossingsAgreeWithTheSweepsOwnGrid) {
  for (const auto& c : machines()) {
    MotoSys sys(c.p);
    const auto v = grid(1.0, c.v_max, 0.05);
    const MotorcycleSweep sw = motorcycle_eigen_sweep(sys, v);
    for (const auto& m : stability_modes()) {
      // Sign changes on the grid, from the labelled points (not the spectra the finder used).
      std::vector<std::size_t> brackets;
      for (std::size_t k = 0; k + 1 < v.size(); ++k) {
        auto re = [&](std::size_t j) {
          double r = sw.points[j].modes[m.first].value.real();
          for (int i = 1; i < m.count; ++i) r = std::max(r, sw.points[j].modes[m.first + i].value.real());
          return r;
        };
        if ((re(k) < 0 && re(k + 1) >= 0) || (re(k) > 0 && re(k + 1) <= 0)) brackets.push_back(k);
      }
      std::vector<StabilityCrossing> found;
      for (const auto& x : sw.crossings)
        if (x.mode == m.name) found.push_back(x);
      ASSERT_EQ(found.size(), brackets.size()) << c.name << ", " << m.name;
      for (std::size_t n = 0; n < found.size(); ++n) {
        const auto& x = found[n];
        EXPECT_EQ(x.v_left, v[brackets[n]]);
        EXPECT_GE(x.v, v[brackets[n]]);
        EXPECT_LE(x.v, v[brackets[n] + 1]);
        EXPECT_EQ(x.direction, x.real_left < 0 ? 1 : -1);
        EXPECT_LT(std::fabs(x.root.real()), 1e-8) << c.name << ", " << m.name;
        // Linear interpolation on the grid: within the bracket's width of the converged speed.
        const double lin = x.v_left + (x.v_right - x.v_left) * x.real_left / (x.real_left - x.real_right);
        EXPECT_NEAR(lin, x.v, 0.05) << c.name << ", " << m.name;
        std::printf("%s: %s crossing at %.9f m/s (%s), grid interpolation %.6f\n", c.name, m.name, x.v,
                    x.direction > 0 ? "unstable above" : "stable above", lin);
      }
    }
  }
}

TEST(MotorcycleModes, WeaveAndCapsizeCrossingsEqualTheBicycleRootFinder) {
  // The benchmark bicycle on round tyres: v_w, v_c between 3 and 3.3 m/s. The bicycle's own
  // finder continues on its own grid (0.25 m/s) with its own bracketing and labels.
  MotoSys sys(round_tyres());
  const MotorcycleSweep sw = motorcycle_eigen_sweep(sys, grid(1.0, 10.0, 0.05));
  const CharacteristicSpeeds cs = characteristic_speeds(sys, 1.0, 10.0, 0.25);
  int n_weave = 0, n_capsize = 0;
  for (const auto& x : sw.crossings) {
    if (x.mode == "weave") {
      ++n_weave;
      EXPECT_EQ(x.direction, -1);
      EXPECT_NEAR(x.v, cs.weave.value(), 1e-8);
    } else if (x.mode == "capsize") {
      ++n_capsize;
      EXPECT_EQ(x.direction, +1);
      EXPECT_NEAR(x.v, cs.capsize.value(), 1e-8);
    }
  }
  EXPECT_EQ(n_weave, 1);
  EXPECT_EQ(n_capsize, 1);
}

TEST(MotorcycleAsBicycle, LabelledEigenvaluesEqualTheTyredBicycles) {
  // rho = 0, no pneumatic trail, damper or air: the motorcycle is the tyred bicycle term for
  // term; through the same analysis the labels and eigenvalues agree to round-off.
  MotoSys moto(test::motorcycle_as_bicycle_params());
  BikeSys::Params pb;
  for (int i = 0; i < Bike::kNp; ++i) pb[i] = moto.parameters()[ModelInfo<Moto>::p(Bike::p_names()[i])];
  BikeSys bike(pb);
  const auto v = grid(5.0, 70.0, 0.25);
  const MotorcycleSweep m = motorcycle_eigen_sweep(moto, v), b = motorcycle_eigen_sweep(bike, v);
  ASSERT_EQ(m.seed.modes.labels, b.seed.modes.labels);
  double worst = 0;
  for (std::size_t k = 0; k < v.size(); ++k)
    for (int i = 0; i < m.spectra[k].size(); ++i)
      worst = std::max(worst, std::abs(m.spectra[k].values[i] - b.spectra[k].values[i]) /
                                  (1.0 + std::abs(b.spectra[k].values[i])));
  std::printf("largest relative eigenvalue difference, 5-70 m/s: %.2e\n", worst);
  EXPECT_LT(worst, 1e-10);
  // Against the bicycle's own analysis (bicycle_eigen_sweep): weave, capsize and castering the
  // same roots; the wobble is the root the bicycle calls "tyre lateral", and the bicycle's
  // "wobble" is this analysis's other tyre oscillation (the two rules differ: see
  // motorcycle_modes.hpp).
  const std::vector<BicycleEigen> own = bicycle_eigen_sweep(bike, v);
  double worst_own = 0;
  for (std::size_t k = 0; k < v.size(); ++k) {
    for (int i = 0; i < 4; ++i)
      worst_own = std::max(worst_own, std::abs(m.spectra[k].values[i] - own[k].modes[i].value) /
                                          (1.0 + std::abs(own[k].modes[i].value)));
    const std::complex<double> w = m.spectra[k].values[kWobbleMode];
    double nearest = INFINITY;
    std::string label;
    for (const auto& r : own[k].modes)
      if (std::abs(r.value - w) < nearest) {
        nearest = std::abs(r.value - w);
        label = r.label;
      }
    EXPECT_EQ(label, "tyre lateral") << "v = " << v[k];
    worst_own = std::max(worst_own, nearest / (1.0 + std::abs(w)));
  }
  EXPECT_LT(worst_own, 1e-10);
  ASSERT_EQ(m.crossings.size(), b.crossings.size());
  for (std::size_t n = 0; n < m.crossings.size(); ++n) {
    EXPECT_EQ(m.crossings[n].mode, b.crossings[n].mode);
    EXPECT_NEAR(m.crossings[n].v, b.crossings[n].v, 1e-8);
  }
}

TEST(MotorcycleModes, BadSpeedsAndALiftedWheelAreRefusedByName) {
  MotoSys sys(test::motorcycle_test_params());
  EXPECT_THROW(motorcycle_eigen_sweep(sys, {}), std::invalid_argument);
  EXPECT_THROW(motorcycle_eigen_sweep(sys, {5.0, 0.0}), std::invalid_argument);
  EXPECT_THROW(motorcycle_eigen_sweep(sys, {6.0, 5.0}), std::invalid_argument);
  EXPECT_THROW(motorcycle_eigen_sweep(sys, {5.0, NAN}), std::invalid_argument);
  try {
    motorcycle_eigen_sweep(sys, grid(5.0, 40.0, 0.5), false);
    ADD_FAILURE() << "the front wheel lifts above 31.2 m/s: expected an error";
  } catch (const std::runtime_error& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("no upright steady state at v = 31.5 m/s"), std::string::npos) << w;
    EXPECT_NE(w.find("a wheel is leaving the road"), std::string::npos) << w;
  }
}
