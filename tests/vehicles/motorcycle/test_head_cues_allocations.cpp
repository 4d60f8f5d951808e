// The motorcycle's rider-head cueing signals in the real-time loop: 200 steps of the C++ and
// the plain-C steppers, each followed by its cueing signals, allocate nothing. An executable of
// its own because it interposes the allocation functions (support/allocation_counter.cpp), which
// the sanitizers' own interposition excludes (scripts/sanitize.sh leaves such executables out).
#include "bikedyn/core/head_cues.hpp"
#include "bikedyn/integrate/realtime_stepper.hpp"
#include "support/allocation_counter.hpp"
#include "vehicles/motorcycle/motorcycle_machine.hpp"

#include "motorcycle.hpp"
#include "motorcycle_stepper.h"

#include <gtest/gtest.h>

using namespace bikedyn;
using test::Moto;
using test::MotoSys;

namespace {
constexpr int kNcue = MOTORCYCLE_HEAD_CUE_COUNT_;
}  // namespace

TEST(MotorcycleHeadCues, TheLoopWithCuesAllocatesNothing) {
  const MotoSys::Params p = test::motorcycle_test_params();
  MotoSys sys(p);
  const SteadyState st = upright_steady_state(sys, 10.0);
  RealTimeStepper<MotoSys> cxx(MotoSys{p});
  ASSERT_TRUE(cxx.reset(st.x));
  static motorcycle_stepper s;
  ASSERT_EQ(motorcycle_stepper_init(&s, p.data()), 0);
  ASSERT_EQ(motorcycle_stepper_reset(&s, 0.0, st.x.data()), 0);
  double in[Moto::kNinputs] = {0.5, 0.0, st.drive_torque, 0.0};
  double c1[kNcue], c2[kNcue];
  int status = 0;
  const auto counts = test::count_allocations([&] {
    for (int k = 0; k < 200; ++k) {
      status |= cxx.step(1e-3, in);
      status |= cxx.head_cues(c1);
      status |= motorcycle_stepper_step(&s, 1e-3, in);
      status |= motorcycle_stepper_head_cues(&s, in, c2);
    }
  });
  EXPECT_EQ(status, 0);
  EXPECT_EQ(counts.allocations(), 0) << test::allocation_sites();
}

