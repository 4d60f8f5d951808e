// Eigenvalues of the tyred bicycle about upright straight running, labelled by mode, and
// its characteristic speeds.
//
// By mirror symmetry the linearisation splits exactly into a lateral block (roll, steer,
// lateral velocity, roll/yaw/steer rates, relaxed slip angles) and an in-plane block
// (height, pitch, forward and vertical velocity, pitch rate, wheel spins, relaxed
// longitudinal slips). The four slowest lateral eigenvalues are the bicycle's own modes,
// labelled as in the benchmark (Meijaard et al. 2007, section 5): weave (the pair that
// merges into an oscillation at v_d), capsize (the slower remaining real root) and
// castering (the faster one). The other modes come from the tyres.
#pragma once

#include "bikedyn/vehicles/bicycle/bicycle.hpp"
#include "bikedyn/analysis/roots.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <complex>
#include <string>
#include <vector>

namespace bikedyn {

struct LabelledEigenvalue {
  std::string label;  // weave, capsize, castering, wobble, tyre lateral, speed, bounce, ...
  std::string block;  // "lateral" or "in-plane"
  std::complex<double> value;
};

struct BicycleEigen {
  double v = 0;
  double steady_residual = 0;
  double block_coupling = 0;  // largest lateral/in-plane coupling entry (0 by symmetry)
  std::vector<LabelledEigenvalue> modes;
  // The bicycle modes: weave has two values (a complex pair, or two reals below v_d).
  std::complex<double> weave[2];
  // Real roots, or one oscillatory pair (conjugates) where they merge at low speed.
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
inline const std::vector<std::string>& in_plane_states() {
  static const std::vector<std::string> s{"z", "rot_y", "vx", "vz", "wy", "omegaR", "omegaF", "kappaR", "kappaF"};
  return s;
}

namespace detail {

inline Eigen::MatrixXd block_of(const LinearModel& lm, const std::vector<std::string>& names,
                                std::vector<std::string>* present, std::vector<int>* indices = nullptr) {
  std::vector<int> idx;
  for (const auto& n : names)
    for (std::size_t i = 0; i < lm.states.size(); ++i)
      if (lm.states[i] == n) {
        idx.push_back(static_cast<int>(i));
        present->push_back(n);
      }
  if (indices) *indices = idx;
  Eigen::MatrixXd A(idx.size(), idx.size());
  for (std::size_t r = 0; r < idx.size(); ++r)
    for (std::size_t c = 0; c < idx.size(); ++c) A(r, c) = lm.A(idx[r], idx[c]);
  return A;
}

// Displacement-like size of each eigenvector component (rates divided by |lambda|,
// angles times a length where they move a wheel), to say which motion dominates a mode.
inline double amplitude(const std::string& n, std::complex<double> c, std::complex<double> lam, double w,
                        double rR, double rF) {
  const double a = std::abs(c), l = std::max(std::abs(lam), 1e-9);
  if (n == "z" || n == "y") return a;
  if (n == "rot_x" || n == "rot_y" || n == "delta" || n == "rot_z") return a * w;
  if (n == "vx" || n == "vy" || n == "vz") return a / l;
  if (n == "wx" || n == "wy" || n == "wz" || n == "delta_rate") return a * w / l;
  if (n == "omegaR") return a * rR / l;
  if (n == "omegaF") return a * rF / l;
  return a * w;  // relaxed slips (angles)
}

}  // namespace detail

// Linearises at the steady state of speed v and labels every eigenvalue.
template <class Model>
BicycleEigen bicycle_eigen(OdeSystem<Model>& sim, double v) {
  using Info = ModelInfo<Model>;
  const SteadyState st = upright_steady_state(sim, v);
  const LinearModel lm = linearize_upright(sim, st);
  BicycleEigen out;
  out.v = v;
  out.steady_residual = st.residual;
  const double w = sim.parameters()[Info::p("w")];
  const double rR = sim.parameters()[Info::p("rR")], rF = sim.parameters()[Info::p("rF")];
  // Lateral block.
  std::vector<std::string> lat_names, ip_names;
  std::vector<int> lat_idx, ip_idx;
  const Eigen::MatrixXd L = detail::block_of(lm, lateral_states(), &lat_names, &lat_idx);
  const Eigen::MatrixXd P = detail::block_of(lm, in_plane_states(), &ip_names, &ip_idx);
  for (int a : lat_idx)
    for (int b : ip_idx)
      out.block_coupling = std::max({out.block_coupling, std::fabs(lm.A(a, b)), std::fabs(lm.A(b, a))});
  Eigen::EigenSolver<Eigen::MatrixXd> el(L);
  std::vector<int> order(L.rows());
  for (int i = 0; i < L.rows(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return std::abs(el.eigenvalues()[a]) < std::abs(el.eigenvalues()[b]);
  });
  // The four slowest: weave, capsize, castering. Below v_d the weave is two positive real
  // roots (the inverted pendulum); capsize and castering may merge into an oscillatory
  // pair at low speed (the Crescendo does; the benchmark bicycle does not).
  std::vector<std::complex<double>> slow;
  for (int k = 0; k < 4; ++k) slow.push_back(el.eigenvalues()[order[k]]);
  std::vector<std::complex<double>> pairs, reals;  // pairs: the member with positive imaginary part
  for (auto z : slow) {
    if (z.imag() > 0) pairs.push_back(z);
    else if (z.imag() == 0) reals.push_back(z);
  }
  std::sort(reals.begin(), reals.end(), [](auto a, auto b) { return a.real() > b.real(); });
  std::sort(pairs.begin(), pairs.end(), [](auto a, auto b) { return a.real() > b.real(); });
  bool classified = true;
  if (pairs.size() == 1 && reals.size() == 2) {
    if (reals[1].real() > 0 && reals[1].real() > pairs[0].real()) {
      out.weave[0] = reals[0];
      out.weave[1] = reals[1];
      out.capsize = pairs[0];
      out.castering = std::conj(pairs[0]);
    } else {
      out.weave[0] = pairs[0];
      out.weave[1] = std::conj(pairs[0]);
      out.capsize = reals[0];
      out.castering = reals[1];
    }
  } else if (reals.size() == 4) {
    out.weave[0] = reals[0];
    out.weave[1] = reals[1];
    out.capsize = reals[2];
    out.castering = reals[3];
  } else if (pairs.size() == 2) {
    out.weave[0] = pairs[0];
    out.weave[1] = std::conj(pairs[0]);
    out.capsize = pairs[1];
    out.castering = std::conj(pairs[1]);
  } else {
    classified = false;
  }
  if (!classified)
    throw std::runtime_error("bicycle_eigen: the four slowest lateral modes at v = " + std::to_string(v) +
                             " m/s are not the bicycle's weave, capsize and castering; the tyres are too soft "
                             "to tell the bicycle's modes from theirs");
  // The tyres' lateral modes: the steer-dominated oscillation is the wobble.
  int wobble_k = -1;
  double wobble_share = -1;
  for (int k = 4; k < L.rows(); ++k) {
    const auto lam = el.eigenvalues()[order[k]];
    if (lam.imag() <= 0) continue;
    double steer = 0, total = 0;
    for (int i = 0; i < L.rows(); ++i) {
      const double a = detail::amplitude(lat_names[i], el.eigenvectors()(i, order[k]), lam, w, rR, rF);
      total += a;
      if (lat_names[i] == "delta" || lat_names[i] == "delta_rate") steer += a;
    }
    if (steer / total > wobble_share) {
      wobble_share = steer / total;
      wobble_k = k;
    }
  }
  for (int k = 4; k < L.rows(); ++k) {
    const auto lam = el.eigenvalues()[order[k]];
    const bool wobble = wobble_k >= 0 && (k == wobble_k || std::abs(lam - std::conj(el.eigenvalues()[order[wobble_k]])) < 1e-9 * std::abs(lam));
    out.modes.push_back({lam.imag() == 0 ? "lateral relaxation" : (wobble ? "wobble" : "tyre lateral"), "lateral", lam});
  }

  // In-plane block: label by the dominant motion.
  Eigen::EigenSolver<Eigen::MatrixXd> ep(P);
  double scale = 0;
  for (int k = 0; k < P.rows(); ++k) scale = std::max(scale, std::abs(ep.eigenvalues()[k]));
  for (int k = 0; k < P.rows(); ++k) {
    const auto lam = ep.eigenvalues()[k];
    std::string label;
    if (std::abs(lam) < 1e-9 * std::max(1.0, scale)) {
      label = "forward speed (neutral)";
    } else {
      double vert = 0, pitch = 0, rear = 0, front = 0, surge = 0;
      for (int i = 0; i < P.rows(); ++i) {
        const auto& n = ip_names[i];
        const double a = detail::amplitude(n, ep.eigenvectors()(i, k), lam, w, rR, rF);
        if (n == "z" || n == "vz") vert += a;
        else if (n == "rot_y" || n == "wy") pitch += a;
        else if (n == "omegaR" || n == "kappaR") rear += a;
        else if (n == "omegaF" || n == "kappaF") front += a;
        else surge += a;
      }
      const double m = std::max({vert, pitch, rear, front, surge});
      label = m == vert ? "bounce" : m == pitch ? "pitch" : m == rear ? "rear wheel spin" : m == front ? "front wheel spin" : "surge";
    }
    out.modes.push_back({label, "in-plane", lam});
  }
  return out;
}

struct CharacteristicSpeeds {
  double weave = std::nan("");    // v_w: the weave's real part falls through zero
  double capsize = std::nan("");  // v_c: the capsize root rises through zero
  int evaluations = 0;
};

// Locates v_w and v_c by Brent's method on the labelled real parts, bracketed by a scan
// from v_min to v_max in steps of dv.
template <class Model>
CharacteristicSpeeds characteristic_speeds(OdeSystem<Model>& sim, double v_min, double v_max, double dv,
                                           double vtol = 1e-12) {
  CharacteristicSpeeds cs;
  auto weave_re = [&](double v) {
    ++cs.evaluations;
    const auto e = bicycle_eigen(sim, v);
    return e.weave_oscillatory() ? e.weave_real() : std::nan("");
  };
  auto capsize = [&](double v) {
    ++cs.evaluations;
    const auto e = bicycle_eigen(sim, v);
    return e.capsize.imag() == 0.0 ? e.capsize.real() : std::nan("");
  };
  double prev_v = v_min, prev_w = weave_re(v_min), prev_c = capsize(v_min);
  for (double v = v_min + dv; v <= v_max + 1e-12; v += dv) {
    const double w = weave_re(v), c = capsize(v);
    if (std::isnan(cs.weave) && prev_w > 0 && w < 0) cs.weave = brent_root(weave_re, prev_v, v, vtol).x;
    if (std::isnan(cs.capsize) && prev_c < 0 && c > 0) cs.capsize = brent_root(capsize, prev_v, v, vtol).x;
    prev_v = v;
    prev_w = w;
    prev_c = c;
  }
  return cs;
}

}  // namespace bikedyn
