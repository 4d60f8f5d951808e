// Exact linearisation of a generated model about a state, from its Jacobian kernels (no
// finite differences), on coordinates where every direction is a true degree of freedom:
// each unit quaternion (4 numbers, 3 freedoms) is replaced by a small rotation about the
// inertial axes, rot_x, rot_y, rot_z, and coordinates the dynamics do not depend on
// (position in the plane, heading, wheel angles) can be dropped, so that no spurious
// zero eigenvalues remain.
#pragma once

#include "bikedyn/core/model_info.hpp"

#include <Eigen/Dense>
#include <unsupported/Eigen/MatrixFunctions>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace bikedyn {

struct LinearModel {
  Eigen::MatrixXd A;  // x' = A x + B w, x in the reduced coordinates below
  Eigen::MatrixXd B;
  std::vector<std::string> states, inputs;
  // Largest |entry| of A's columns that were dropped (must be ~0 for a coordinate the
  // dynamics truly do not depend on); reported so that a wrong drop cannot go unseen.
  double dropped_column_norm = 0.0;
  int index(const std::string& name) const {
    for (std::size_t i = 0; i < states.size(); ++i)
      if (states[i] == name) return static_cast<int>(i);
    throw std::invalid_argument("linear model has no state '" + name + "'");
  }
};

// Tangent map of a unit quaternion q = (w, x, y, z) for a small rotation theta about the
// inertial axes, q(theta) = exp(theta/2) (x) q: dq = E theta (4x3) and theta = P dq (3x4).
inline Eigen::Matrix<double, 4, 3> quaternion_tangent(const double* q) {
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  Eigen::Matrix<double, 4, 3> E;
  // (0, t) (x) (w, v) = (-t.v, w t + t x v), halved.
  E << -x, -y, -z,
        w,  z, -y,
       -z,  w,  x,
        y, -x,  w;
  return 0.5 * E;
}

// Linearises at (t, x) with inputs at their current values. `drop` names coordinates of
// the reduced state to remove (e.g. "x", "y", "rot_z", "thetaR"); their rows are
// removed and their columns must vanish.
//
// yaw_rate r != 0 linearises about a relative equilibrium that yaws at rate r about the
// inertial z axis (a steady turn, analysis/steady_turn.hpp), in the co-rotating description:
// the motion is x(t) = g(t) (x0 + xi(t)) with g(t) the rotation by r t about z (it turns the
// position x, y and the quaternion, q -> exp(r t e_z / 2) (x) q), and by the symmetry of the
// flat road xi' = f(x0 + xi) - r Omega(x0 + xi), Omega the rotation's generator:
// Omega = (-y, x) on the position and 0.5 (0, e_z) (x) q on a quaternion. Its Jacobian is
// J - r dOmega/dx, constant along the turn. The yaw direction of the quaternion (rot_z, the
// rotation about the vertical) is then dropped as upright: its column vanishes because the
// dynamics do not depend on the heading.
// System: an unconstrained system with an exact Jacobian (OdeSystem<Model>).
template <class System>
LinearModel linearize(System& sys, double t, const typename System::State& x,
                      const std::vector<std::string>& drop = {}, double yaw_rate = 0.0) {
  using Model = typename System::Model;
  static_assert(System::kExactJacobian, "linearize uses the system's exact Jacobian");
  constexpr int kN = System::kN;
  typename System::Jacobian J;
  if (sys.jacobian(t, x.data(), J.data()) != 0)
    throw std::runtime_error(std::string("linearize: Jacobian failed: ") + sys.last_error());
  Eigen::MatrixXd Bfull = Eigen::MatrixXd::Zero(kN, Model::kNinputs);
  if (Model::kNinputs > 0) {
    Eigen::Matrix<double, kN, Model::kNinputs == 0 ? 1 : Model::kNinputs> Bm;
    if (sys.input_jacobian(t, x.data(), Bm.data()) != 0)
      throw std::runtime_error(std::string("linearize: input Jacobian failed: ") + sys.last_error());
    Bfull = Bm.leftCols(Model::kNinputs);
  }

  // Full names and the maps between full (kN) and tangent (kN - nquat) coordinates.
  const auto full_names = ModelInfo<Model>::state_names();
  if (yaw_rate != 0.0) {
    // - r dOmega/dx: 0.5 (0, 0, 0, 1) (x) (w, a, b, c) = 0.5 (-c, -b, a, w).
    for (int k : Model::kQuaternions) {
      J(k + 0, k + 3) += 0.5 * yaw_rate;
      J(k + 1, k + 2) += 0.5 * yaw_rate;
      J(k + 2, k + 1) -= 0.5 * yaw_rate;
      J(k + 3, k + 0) -= 0.5 * yaw_rate;
    }
    int ix = -1, iy = -1;
    for (int i = 0; i < kN; ++i) {
      if (full_names[i] == "x") ix = i;
      if (full_names[i] == "y") iy = i;
    }
    if (ix >= 0 && iy >= 0) {
      J(ix, iy) += yaw_rate;
      J(iy, ix) -= yaw_rate;
    }
  }
  const int nt = kN - Model::kNquaternions;
  Eigen::MatrixXd T = Eigen::MatrixXd::Zero(kN, nt);  // full = T tangent
  Eigen::MatrixXd P = Eigen::MatrixXd::Zero(nt, kN);  // tangent = P full
  std::vector<std::string> names;
  int col = 0;
  for (int i = 0; i < kN;) {
    const bool quat = std::find(Model::kQuaternions.begin(), Model::kQuaternions.end(), i) !=
                      Model::kQuaternions.end();
    if (quat) {
      const auto E = quaternion_tangent(x.data() + i);
      T.block(i, col, 4, 3) = E;
      // For a unit quaternion E^T E = I/4, so P = 4 E^T inverts E on the tangent space.
      P.block(col, i, 3, 4) = 4.0 * E.transpose();
      const std::string suffix = Model::kNquaternions > 1 ? "_" + full_names[i] : "";
      for (const char* a : {"rot_x", "rot_y", "rot_z"}) names.push_back(a + suffix);
      i += 4;
      col += 3;
    } else {
      T(i, col) = 1.0;
      P(col, i) = 1.0;
      names.push_back(full_names[i]);
      ++i;
      ++col;
    }
  }
  const Eigen::MatrixXd At = P * J * T;
  const Eigen::MatrixXd Bt = P * Bfull;

  std::vector<int> keep, dropped;
  LinearModel lm;
  for (int i = 0; i < nt; ++i)
    (std::find(drop.begin(), drop.end(), names[i]) != drop.end() ? dropped : keep).push_back(i);
  // A dropped coordinate must not influence any kept rate.
  for (int c : dropped)
    for (int r : keep) lm.dropped_column_norm = std::max(lm.dropped_column_norm, std::fabs(At(r, c)));
  for (const auto& d : drop)
    if (std::find(names.begin(), names.end(), d) == names.end())
      throw std::invalid_argument("linearize: no coordinate '" + d + "' to drop");
  const int n = static_cast<int>(keep.size());
  lm.A.resize(n, n);
  lm.B.resize(n, Model::kNinputs);
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) lm.A(r, c) = At(keep[r], keep[c]);
    for (int c = 0; c < Model::kNinputs; ++c) lm.B(r, c) = Bt(keep[r], c);
    lm.states.push_back(names[keep[r]]);
  }
  lm.inputs = table_names(Model::inputs_names());
  return lm;
}

// Zero-order-hold discretisation of x' = A x + B w over a step h (w constant across it):
// expm(h [[A, B], [0, 0]]) = [[Ad, Bd], [0, I]], x(t + h) = Ad x(t) + Bd w.
inline void zoh_discretise(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double h, Eigen::MatrixXd& Ad,
                           Eigen::MatrixXd& Bd) {
  const Eigen::Index n = A.rows(), m = B.cols();
  Eigen::MatrixXd aug = Eigen::MatrixXd::Zero(n + m, n + m);
  aug.topLeftCorner(n, n) = A * h;
  aug.topRightCorner(n, m) = B * h;
  const Eigen::MatrixXd E = aug.exp();
  Ad = E.topLeftCorner(n, n);
  Bd = E.topRightCorner(n, m);
}

}  // namespace bikedyn
