// Random states of the Whipple bicycle with tyres (bicycle_relax, and the motorcycle built on it)
// for its tests and the typed suites over every model: both tyres pressed into the road, away
// from the kinks of the normal force.
#pragma once

#include "bikedyn/vehicles/bicycle/bicycle.hpp"

#include "bicycle_relax.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>

namespace bikedyn::test {

using Bike = models::BicycleRelax;
using BikeSys = OdeSystem<Bike>;
using BikeInfo = ModelInfo<Bike>;

inline BikeSys::Params default_params() {
  return bicycle_model_parameters<Bike>(BicycleParameters::benchmark(), default_tyres());
}

// A random state with both tyres compressed between 0.5 and 2 static deflections: random
// orientation (roll up to 0.6 rad, any heading, steer up to 0.4 rad), speeds and slips,
// then the height and pitch adjusted (secant steps) so that the contacts press the road.
template <class Model, class Rng>
typename OdeSystem<Model>::State random_state(Rng& rng, OdeSystem<Model>& sim) {
  using BikeInfo = ModelInfo<Model>;
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  const auto& p = sim.parameters();
  typename OdeSystem<Model>::State x;
  x.setZero();
  const double roll = 0.6 * U(rng), yaw = M_PI * U(rng), v = 5.0 + 3.0 * U(rng);
  double pitch = 0.0;
  auto orient = [&](double pt) {
    // R = Rz(yaw) Rx(roll) Ry(pitch) as a quaternion product.
    const Eigen::Quaterniond q = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                                 Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()) *
                                 Eigen::AngleAxisd(pt, Eigen::Vector3d::UnitY());
    x[BikeInfo::state("qw")] = q.w();
    x[BikeInfo::state("qx")] = q.x();
    x[BikeInfo::state("qy")] = q.y();
    x[BikeInfo::state("qz")] = q.z();
  };
  x[BikeInfo::state("x")] = 3.0 * U(rng);
  x[BikeInfo::state("y")] = 3.0 * U(rng);
  x[BikeInfo::state("delta")] = 0.4 * U(rng);
  x[BikeInfo::state("thetaR")] = M_PI * U(rng);
  x[BikeInfo::state("thetaF")] = M_PI * U(rng);
  x[BikeInfo::state("vx")] = v;
  x[BikeInfo::state("vy")] = 0.5 * U(rng);
  x[BikeInfo::state("vz")] = 0.1 * U(rng);
  x[BikeInfo::state("wx")] = U(rng);
  x[BikeInfo::state("wy")] = 0.3 * U(rng);
  x[BikeInfo::state("wz")] = U(rng);
  x[BikeInfo::state("delta_rate")] = 2.0 * U(rng);
  x[BikeInfo::state("omegaR")] = v / p[BikeInfo::p("rR")] * (1 + 0.05 * U(rng));
  x[BikeInfo::state("omegaF")] = v / p[BikeInfo::p("rF")] * (1 + 0.05 * U(rng));
  for (const char* s : {"kappaR", "kappaF"}) x[BikeInfo::state(s)] = 0.02 * U(rng);
  for (const char* s : {"alphaR", "alphaF"}) x[BikeInfo::state(s)] = 0.05 * U(rng);
  // A leaning rider (motorcycle_rider): lean up to 0.3 rad either way, and a lean rate.
  for (int i = 0; i < Model::kNq; ++i)
    if (std::string(Model::q_names()[i]) == "phiL") {
      x[i] = 0.3 * U(rng);
      x[BikeInfo::state("phiL_rate")] = U(rng);
    }
  const double defl = 0.005 * (1.25 + 0.75 * U(rng));
  Eigen::Matrix<double, Model::kNoutputs, 1> y;
  auto heights = [&](double z, double pt) {
    orient(pt);
    x[BikeInfo::state("z")] = z;
    sim.outputs(0.0, x.data(), y.data());
    return std::pair{y[BikeInfo::output("heightR")], y[BikeInfo::output("heightF")]};
  };
  double z = p[BikeInfo::p("rR")] * std::cos(roll);
  for (int it = 0; it < 30; ++it) {  // rear by z, front by pitch (secant-free: unit slopes)
    auto [hr, hf] = heights(z, pitch);
    z -= hr + defl;
    auto [hr2, hf2] = heights(z, pitch);
    (void)hr2;
    pitch += (hf2 + defl) / p[BikeInfo::p("w")];
  }
  heights(z, pitch);
  return x;
}

// Random states whose tyres are loaded away from the kinks of the normal force: the
// damping must not cancel more than half the spring force (see finite_differences.hpp).
template <class Model, class Rng>
typename OdeSystem<Model>::State random_loaded_state(Rng& rng, OdeSystem<Model>& sim) {
  using BikeInfo = ModelInfo<Model>;
  const auto& p = sim.parameters();
  Eigen::Matrix<double, Model::kNoutputs, 1> y;
  for (int attempt = 0; attempt < 1000; ++attempt) {
    typename OdeSystem<Model>::State x = random_state(rng, sim);
    sim.outputs(0, x.data(), y.data());
    const double springR = -p[BikeInfo::p("kzR")] * y[BikeInfo::output("heightR")];
    const double springF = -p[BikeInfo::p("kzF")] * y[BikeInfo::output("heightF")];
    if (y[BikeInfo::output("FzR")] > 0.5 * springR && y[BikeInfo::output("FzF")] > 0.5 * springF &&
        y[BikeInfo::output("FzR")] < 1.5 * springR && y[BikeInfo::output("FzF")] < 1.5 * springF)
      return x;
  }
  throw std::runtime_error("no loaded random state found");
}

}  // namespace bikedyn::test
