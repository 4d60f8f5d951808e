// The motorcycle in the typed suites over every model (support/test_model.hpp), as the tyred
// bicycle (vehicles/bicycle/test_model.hpp, TwoWheelerTestModel) on the test machine of
// motorcycle_machine.hpp (every term the motorcycle adds switched on); the integration starts
// upright at 5 m/s on the machine without air, whose straight running needs no drive.
#pragma once

#include "vehicles/bicycle/test_model.hpp"
#include "vehicles/motorcycle/motorcycle_machine.hpp"

namespace bikedyn::test {

struct MotorcycleMachine {
  static constexpr const char* kGeneratorModel = "motorcycle";
  static constexpr const char* kVehicle = "motorcycle";
  static constexpr int kFiniteDifferencePoints = 200;
  static constexpr int kSystemJacobianPoints = 50;
  // As the tyred bicycle's: GiNaC takes seconds a point.
  static constexpr int kGinacPointsSmall = 3, kGinacPointsLarge = 1;
  static MotoSys::Params params() { return motorcycle_test_params(); }
  static MotoSys::Params start_params() { return motorcycle_as_bicycle_params(); }
};

template <>
struct TestModel<models::Motorcycle> : TwoWheelerTestModel<models::Motorcycle, MotorcycleMachine> {};

// The motorcycle with a leaning rider: the same machine, random rider lean and lean rate
// (bicycle_states.hpp). Fewer points than the motorcycle's: its code is the motorcycle's but for
// the fifth body, whose terms every point exercises.
struct MotorcycleRiderMachine {
  static constexpr const char* kGeneratorModel = "motorcycle_rider";
  static constexpr const char* kVehicle = "motorcycle";
  static constexpr int kFiniteDifferencePoints = 100;
  static constexpr int kSystemJacobianPoints = 25;
  // GiNaC: one point each (the suite takes ~35 s with two for the small kernels).
  static constexpr int kGinacPointsSmall = 1, kGinacPointsLarge = 1;
  static MotoRiderSys::Params params() { return motorcycle_rider_test_params(); }
  static MotoRiderSys::Params start_params() { return motorcycle_rider_as_bicycle_params(); }
};

template <>
struct TestModel<models::MotorcycleRider> : TwoWheelerTestModel<models::MotorcycleRider, MotorcycleRiderMachine> {};

}  // namespace bikedyn::test
