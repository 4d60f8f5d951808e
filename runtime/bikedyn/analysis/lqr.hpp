// Linear-quadratic state feedback for a linearised model x' = A x + B w: the gain K of
// w = -K x that minimises the integral of x'Qx + w'Rw, computed on the zero-order-hold
// discretisation at a step h (exact for a controller sampled at h, and the continuous
// optimum as h -> 0).
//
// The discrete algebraic Riccati equation
//   P = Ad'P Ad - Ad'P Bd (R h + Bd'P Bd)^-1 Bd'P Ad + Q h
// is solved by the structure-preserving doubling algorithm (Chu, Fan, Lin and Wang, 2004):
//   A_{k+1} = A_k (I + G_k H_k)^-1 A_k
//   G_{k+1} = G_k + A_k (I + G_k H_k)^-1 G_k A_k'
//   H_{k+1} = H_k + A_k' H_k (I + G_k H_k)^-1 A_k,
// with A_0 = Ad, G_0 = Bd (R h)^-1 Bd', H_0 = Q h; H_k converges quadratically to P where
// (Ad, Bd) is stabilisable and the unstable modes are seen by Q. Every result is checked:
// the Riccati residual and the closed loop's spectral radius are returned, and a gain
// that does not stabilise the sampled loop is refused.
#pragma once

#include "bikedyn/analysis/linearize.hpp"  // zoh_discretise

#include <Eigen/Dense>

#include <cmath>
#include <complex>
#include <stdexcept>
#include <string>

namespace bikedyn {

struct LqrGain {
  Eigen::MatrixXd K;         // w = -K x
  Eigen::MatrixXd P;         // the Riccati solution (cost-to-go x'P x)
  double h = 0;              // the design step [s]
  double riccati_residual = 0;  // max |residual| / max |P|
  double spectral_radius = 0;   // of Ad - Bd K (below 1: the sampled loop is stable)
  int iterations = 0;
};

inline LqrGain lqr_gain(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                        const Eigen::MatrixXd& R, double h, int max_iterations = 60) {
  const Eigen::Index n = A.rows(), m = B.cols();
  if (A.cols() != n || B.rows() != n || Q.rows() != n || Q.cols() != n || R.rows() != m || R.cols() != m)
    throw std::invalid_argument("lqr_gain: A, B, Q, R have inconsistent sizes");
  if (!(h > 0) || !std::isfinite(h)) throw std::invalid_argument("lqr_gain: the design step must be positive");
  if (!A.allFinite() || !B.allFinite() || !Q.allFinite() || !R.allFinite())
    throw std::invalid_argument("lqr_gain: A, B, Q or R is not finite");
  Eigen::LLT<Eigen::MatrixXd> Rllt(R * h);
  if (Rllt.info() != Eigen::Success) throw std::invalid_argument("lqr_gain: R must be symmetric positive definite");
  Eigen::MatrixXd Ad, Bd;
  zoh_discretise(A, B, h, Ad, Bd);
  Eigen::MatrixXd Ak = Ad, Gk = Bd * Rllt.solve(Bd.transpose()), Hk = Q * h;
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
  LqrGain out;
  out.h = h;
  for (int k = 0; k < max_iterations; ++k) {
    const Eigen::PartialPivLU<Eigen::MatrixXd> W(I + Gk * Hk);
    const Eigen::MatrixXd WA = W.solve(Ak), WG = W.solve(Gk);
    const Eigen::MatrixXd Hn = Hk + Ak.transpose() * Hk * WA;
    Gk = Gk + Ak * WG * Ak.transpose();
    Ak = Ak * WA;
    const double change = (Hn - Hk).cwiseAbs().maxCoeff(), size = Hn.cwiseAbs().maxCoeff();
    Hk = 0.5 * (Hn + Hn.transpose());
    out.iterations = k + 1;
    if (!Hk.allFinite()) throw std::runtime_error("lqr_gain: the doubling iteration diverged");
    if (change <= 1e-13 * size) break;
  }
  out.P = Hk;
  const Eigen::MatrixXd S = R * h + Bd.transpose() * out.P * Bd;
  out.K = S.llt().solve(Bd.transpose() * out.P * Ad);
  const Eigen::MatrixXd res = Ad.transpose() * out.P * Ad - Ad.transpose() * out.P * Bd * out.K + Q * h - out.P;
  out.riccati_residual = res.cwiseAbs().maxCoeff() / std::max(out.P.cwiseAbs().maxCoeff(), 1e-300);
  const Eigen::MatrixXd closed = Ad - Bd * out.K;
  const Eigen::VectorXcd ev = closed.eigenvalues();
  out.spectral_radius = ev.cwiseAbs().maxCoeff();
  if (!(out.spectral_radius < 1.0) || !(out.riccati_residual < 1e-6))
    throw std::runtime_error("lqr_gain: no stabilising solution (closed-loop spectral radius " +
                             std::to_string(out.spectral_radius) + ", Riccati residual " +
                             std::to_string(out.riccati_residual) +
                             "): an unstable mode is not controllable by the inputs or not weighted by Q");
  return out;
}

}  // namespace bikedyn
