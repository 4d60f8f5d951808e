// Heap allocations around kernel calls, the simulator's model evaluations and CVODE
// steps after set-up must be zero (CONVENTIONS.md: "allocate everything once at setup;
// the step loop allocates nothing"). Counted by interposing the allocator
// (support/allocation_counter.cpp); a failure lists where the allocations came from.
#include "support/allocation_counter.hpp"
#include "support/model_kernels.hpp"
#include "support/wheel_models.hpp"
#include "support/wheel_states.hpp"

#include "bikedyn/integrate/simulator.hpp"
#include "bikedyn/vehicles/wheel/wheel.hpp"

#include <gtest/gtest.h>

#include <random>

namespace bikedyn::test {
namespace {

// The counter itself counts (else every test below would pass vacuously).
TEST(AllocationCounter, SeesMallocAndNew) {
  void* volatile sink = nullptr;
  const auto c = count_allocations([&] {
    void* p = std::malloc(24);
    sink = p;
    std::free(p);
    auto* v = new std::vector<double>(100);
    sink = v;
    delete v;
  });
  EXPECT_EQ(c.malloc, 1);
  EXPECT_EQ(c.new_, 2);  // the vector object and its buffer
  EXPECT_EQ(c.free, 3);
  (void)sink;
}

template <class Model>
class AllocationTest : public ::testing::Test {};
TYPED_TEST_SUITE(AllocationTest, AllWheelModels, ModelNames);

TYPED_TEST(AllocationTest, KernelCallsAllocateNothing) {
  using Model = TypeParam;
  std::mt19937_64 rng(3);
  const auto p = default_parameters<Model>();
  double x[Model::kNq + Model::kNu + Model::kNz];
  random_wheel_state<Model>(rng, p.data(), x);
  const KernelPoint pt = point_from_state<Model>(x, p, std::vector<double>(Model::kNu, 1.0));
  std::vector<double> out(4096);
  for (const auto& k : all_kernels<Model>()) {
    ASSERT_LT(k.size, out.size());
    const auto c = count_allocations([&] {
      for (int i = 0; i < 10; ++i) k.call(pt, out.data());
    });
    EXPECT_EQ(c.allocations(), 0) << k.name << " allocated:\n" << allocation_sites();
  }
}

template <class Model>
class SimulatorAllocationTest : public ::testing::Test {};
TYPED_TEST_SUITE(SimulatorAllocationTest, WheelVariants, ModelNames);

TYPED_TEST(SimulatorAllocationTest, RhsJacobianAndOutputsAllocateNothing) {
  using Model = TypeParam;
  using Sim = OdeSystem<Model>;
  const typename Sim::Params p = Eigen::Map<const typename Sim::Params>(Model::p_defaults());
  Sim sim(p);
  const typename Sim::State x = rolling_wheel_state<Model>(p, RollingWheelStart{});
  typename Sim::State xdot;
  typename Sim::Jacobian J;
  Eigen::Matrix<double, Model::kNoutputs, 1> y;
  const auto c = count_allocations([&] {
    for (int i = 0; i < 10; ++i) {
      sim.rhs(0.0, x.data(), xdot.data());
      sim.jacobian(0.0, x.data(), J.data());
      sim.outputs(0.0, x.data(), y.data());
    }
  });
  EXPECT_EQ(c.allocations(), 0) << allocation_sites();
}

// CVODE steps after prepare(): the Euler disc, with the stop condition that the CLI
// uses (root finding) and quaternion projection, through advance() to output times and
// through step().
TYPED_TEST(SimulatorAllocationTest, CvodeStepsAfterPrepareAllocateNothing) {
  using Model = TypeParam;
  using Sim = Simulator<Model>;
  const typename Sim::Params p = Eigen::Map<const typename Sim::Params>(Model::p_defaults());
  const auto x0 = rolling_wheel_state<Model>(p, RollingWheelStart{});
  for (bool with_stop : {false, true}) {
    Sim sim(p);
    if (with_stop) sim.add_stop({"sin_theta", 0.1, -1, "the wheel lies nearly flat"});
    sim.prepare(x0, 0.0, 10.0);
    int flag = 0;
    const auto advanced = count_allocations([&] {
      for (int k = 1; k <= 2000 && flag >= 0 && flag != CV_ROOT_RETURN; ++k) flag = sim.advance(1e-3 * k);
    });
    ASSERT_GE(flag, 0) << sim.system().last_error();
    EXPECT_EQ(advanced.allocations(), 0) << (with_stop ? "with" : "without") << " a stop condition, "
                                         << sim.stats().steps << " steps by advance() to t = " << sim.time()
                                         << " allocated:\n"
                                         << allocation_sites();
    const long steps_before = sim.stats().steps;
    const auto stepped = count_allocations([&] {
      for (int k = 0; k < 2000 && flag >= 0 && flag != CV_ROOT_RETURN && flag != CV_TSTOP_RETURN; ++k)
        flag = sim.step(10.0);
    });
    ASSERT_GE(flag, 0) << sim.system().last_error();
    EXPECT_EQ(stepped.allocations(), 0) << (with_stop ? "with" : "without") << " a stop condition, "
                                        << sim.stats().steps - steps_before << " calls of step() allocated:\n"
                                        << allocation_sites();
    std::printf("  %s %s stop: %ld steps; allocations: %ld in advance(), %ld in step()\n", Model::kName,
                with_stop ? "with" : "without", sim.stats().steps, advanced.allocations(), stepped.allocations());
  }
}

}  // namespace
}  // namespace bikedyn::test
