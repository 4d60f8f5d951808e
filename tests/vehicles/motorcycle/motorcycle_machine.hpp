// The machine the motorcycle's tests run on: the benchmark bicycle on the default tyres (as the
// tyred bicycle's tests), with every term the motorcycle adds switched on at a magnitude chosen
// for the tests (not a machine's data): crown radii, pneumatic trails, a steering damper, drag
// and lift at a centre of pressure above the rear frame's centre of mass.
#pragma once

#include "bikedyn/vehicles/bicycle/bicycle.hpp"
#include "bikedyn/io/tyre_data.hpp"

#include "motorcycle.hpp"
#include "motorcycle_rider.hpp"

namespace bikedyn::test {

using Moto = models::Motorcycle;
using MotoSys = OdeSystem<Moto>;

// The motorcycle's defaults: the tyred bicycle (rho = tp = 0, no damper, no air).
inline MotoSys::Params motorcycle_as_bicycle_params() {
  return bicycle_model_parameters<Moto>(BicycleParameters::benchmark(), default_tyres());
}

// The motorcycle's test machine on a model built on it (the same parameter names).
template <class Model>
void switch_on_motorcycle_terms(typename OdeSystem<Model>::Params& p) {
  using P = typename Model::P;
  p[P::rhoR] = 0.02;
  p[P::rhoF] = 0.015;
  p[P::tpR] = 0.012;
  p[P::tpF] = 0.008;
  p[P::c_steer] = 0.4;
  p[P::CdA] = 0.45;
  p[P::ClA] = 0.08;
  p[P::xA] = 0.35;
  p[P::zA] = -1.1;  // benchmark axes, z down: 1.1 m above the road
}

inline MotoSys::Params motorcycle_test_params() {
  using P = Moto::P;
  MotoSys::Params p = motorcycle_as_bicycle_params();
  p[P::rhoR] = 0.02;
  p[P::rhoF] = 0.015;
  p[P::tpR] = 0.012;
  p[P::tpF] = 0.008;
  p[P::c_steer] = 0.4;
  p[P::CdA] = 0.45;
  p[P::ClA] = 0.08;
  p[P::xA] = 0.35;
  p[P::zA] = -1.1;  // benchmark axes, z down: 1.1 m above the road
  return p;
}

// The motorcycle with a leaning rider (motorcycle_rider) on the same machine, its upper body at
// its defaults (assumed values, generator/models/bicycle.cpp).
using MotoRider = models::MotorcycleRider;
using MotoRiderSys = OdeSystem<MotoRider>;

inline MotoRiderSys::Params motorcycle_rider_as_bicycle_params() {
  return bicycle_model_parameters<MotoRider>(BicycleParameters::benchmark(), default_tyres());
}

inline MotoRiderSys::Params motorcycle_rider_test_params() {
  MotoRiderSys::Params p = motorcycle_rider_as_bicycle_params();
  switch_on_motorcycle_terms<MotoRider>(p);
  return p;
}

}  // namespace bikedyn::test
