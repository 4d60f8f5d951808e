// The parameter terms (issue 9, point 3) are never stale: after a parameter changes through
// any public path of the runtime, every result equals, bit for bit, that of a system built
// fresh with the new parameters. The paths: OdeSystem::set_parameters (the tyred bicycle),
// ConstrainedSystem::set_parameters (the no-slip bicycle), and the C stepper's s->p written
// between steps, then read by step, rates and outputs (the FMU's fmi2SetReal on a tunable
// parameter writes s->p of its stepper: tests/fmu/fmu_host.c checks that path). Each
// parameter is changed on its own, so a term that misses one of its parameters shows.
// Kernels given the terms of other parameters do compute something else (checked too), so
// these comparisons can fail.
#include "bikedyn/vehicles/whipple/whipple_bicycle.hpp"
#include "vehicles/bicycle/bicycle_states.hpp"

#include "bicycle_relax.hpp"
#include "bicycle_relax_stepper.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

using namespace bikedyn;

namespace {

using Bike = models::BicycleRelax;
using BikeSys = OdeSystem<Bike>;

bool same_bits(const double* a, const double* b, int n) { return std::memcmp(a, b, sizeof(double) * n) == 0; }
template <class A>
bool same_bits(const A& a, const A& b) {
  return same_bits(a.data(), b.data(), static_cast<int>(a.size()));
}

// A changed value of parameter i: 1 % more, or a small positive value for a zero.
double changed(double v) { return v != 0.0 ? v * 1.01 : 1e-3; }

// A state of the tyred bicycle that moves every tyre force: the steady state at 5 m/s with
// roll rate, steer and slip (bench_step_jacobians' point).
BikeSys::State bike_state() {
  BikeSys sys(test::default_params());
  BikeSys::State x = upright_steady_state(sys, 5.0).x;
  x[ModelInfo<Bike>::state("wx")] = 0.3;
  x[ModelInfo<Bike>::state("delta")] = 0.05;
  x[ModelInfo<Bike>::state("alphaF")] = 0.01;
  return x;
}

struct BikeResult {
  int status = 0;
  BikeSys::State xdot;
  BikeSys::Jacobian J;
  Eigen::Matrix<double, BikeSys::kN, Bike::kNinputs> B;
  Eigen::Matrix<double, Bike::kNoutputs, 1> y;
  bool operator==(const BikeResult& o) const {
    return status == o.status && same_bits(xdot, o.xdot) && same_bits(J, o.J) && same_bits(B, o.B) &&
           same_bits(y, o.y);
  }
};

BikeResult evaluate(BikeSys& sys, const BikeSys::State& x) {
  BikeResult r;
  r.xdot.setZero();
  r.J.setZero();
  r.B.setZero();
  r.y.setZero();
  r.status = sys.rhs(0.0, x.data(), r.xdot.data());
  r.status = r.status * 10 + sys.jacobian(0.0, x.data(), r.J.data());
  r.status = r.status * 10 + sys.input_jacobian(0.0, x.data(), r.B.data());
  r.status = r.status * 10 + sys.outputs(0.0, x.data(), r.y.data());
  return r;
}

TEST(ParameterTerms, OdeSystemSetParametersEqualsAFreshSystem) {
  const BikeSys::Params p0 = test::default_params();
  const BikeSys::State x = bike_state();
  BikeSys used(p0);
  const BikeResult r0 = evaluate(used, x);
  ASSERT_EQ(r0.status, 0) << used.last_error();
  ASSERT_GT(Bike::kNterms, 0);
  int term_changes = 0, result_changes = 0;
  std::string unchanged;
  for (int i = 0; i < Bike::kNp; ++i) {
    BikeSys::Params p1 = p0;
    p1[i] = changed(p0[i]);
    used.set_parameters(p1);
    BikeSys fresh(p1);
    const std::string name = Bike::p_names()[i];
    EXPECT_TRUE(same_bits(used.terms(), fresh.terms(), Bike::kNterms)) << "terms after changing " << name;
    const BikeResult r1 = evaluate(used, x);
    EXPECT_TRUE(r1 == evaluate(fresh, x)) << "results after changing " << name << " by set_parameters";
    term_changes += !same_bits(used.terms(), BikeSys(p0).terms(), Bike::kNterms);
    result_changes += !(r1 == r0);
    if (r1 == r0) unchanged += name + " ";
    // And back: the system's first results again.
    used.set_parameters(p0);
    EXPECT_TRUE(evaluate(used, x) == r0) << "results after restoring " << name;
  }
  // Most parameters enter some term and change some result (not all at this one state: a
  // tyre coefficient can multiply a slip that is zero here).
  EXPECT_GT(term_changes, Bike::kNp / 2);
  EXPECT_GT(result_changes, Bike::kNp / 2) << "unchanged by: " << unchanged;
  std::printf("parameters entering terms: %d of %d; results unchanged at this state by: %s\n", term_changes,
              Bike::kNp, unchanged.c_str());
}

TEST(ParameterTerms, StaleTermsGiveOtherResults) {
  // What the tests above guard against: M and f of the parameters p1 computed with the
  // terms of p0 are not those of p1 (the steer axis tilt enters through sin and cos terms).
  const BikeSys::Params p0 = test::default_params();
  BikeSys::Params p1 = p0;
  p1[Bike::P::lambda] = changed(p0[Bike::P::lambda]);
  const BikeSys::State x = bike_state();
  const double* q = x.data();
  const double* u = q + Bike::kNq;
  const double* z = u + Bike::kNu;
  const double in[Bike::kNinputs] = {};
  std::array<double, Bike::kNtermsStorage> t0{}, t1{};
  ASSERT_EQ(Bike::parameter_terms(p0.data(), t0.data()), 0);
  ASSERT_EQ(Bike::parameter_terms(p1.data(), t1.data()), 0);
  std::array<double, Bike::kNu * Bike::kNu> m_fresh{}, m_stale{};
  std::array<double, Bike::kNu> f_fresh{}, f_stale{};
  ASSERT_EQ(Bike::dynamics(0.0, q, u, z, in, p1.data(), t1.data(), m_fresh.data(), f_fresh.data()), 0);
  ASSERT_EQ(Bike::dynamics(0.0, q, u, z, in, p1.data(), t0.data(), m_stale.data(), f_stale.data()), 0);
  EXPECT_FALSE(same_bits(m_fresh, m_stale) && same_bits(f_fresh, f_stale));
}

// ---- The no-slip bicycle: ConstrainedSystem::set_parameters -------------------------------

struct WhippleResult {
  int status = 0;
  WhippleSystem::State xdot;
  Eigen::Matrix<double, WhippleSystem::kNout, 1> y;  // the outputs and the constraint diagnostics
  bool operator==(const WhippleResult& o) const {
    return status == o.status && same_bits(xdot, o.xdot) && same_bits(y, o.y);
  }
};

WhippleResult evaluate(WhippleSystem& sys, const WhippleSystem::State& x) {
  WhippleResult r;
  r.xdot.setZero();
  r.y.setZero();
  r.status = sys.rhs(0.0, x.data(), r.xdot.data());
  r.status = r.status * 10 + sys.outputs(0.0, x.data(), r.y.data());
  return r;
}

TEST(ParameterTerms, ConstrainedSystemSetParametersEqualsAFreshSystem) {
  // The system solves the holonomic constraint by Newton's method from its last solution,
  // so results depend on what it evaluated before (to round-off): `used` and `fresh` are
  // compared with the same history, both new, `used` built with p0 and then given p1.
  const WhippleSystem::Params p0 = Eigen::Map<const WhippleSystem::Params>(WhippleModel::p_defaults());
  WhippleStart start;
  start.roll = 0.1;
  start.steer = 0.05;
  WhippleSystem starter(p0);
  const WhippleSystem::State x = whipple_start_state(starter, start);
  WhippleSystem base(p0);
  const WhippleResult r0 = evaluate(base, x);
  ASSERT_EQ(r0.status, 0) << base.last_error();
  ASSERT_GT(WhippleModel::kNterms, 0);
  int result_changes = 0;
  for (int i = 0; i < WhippleModel::kNp; ++i) {
    WhippleSystem::Params p1 = p0;
    p1[i] = changed(p0[i]);
    WhippleSystem used(p0);
    used.set_parameters(p1);
    WhippleSystem fresh(p1);
    const std::string name = WhippleModel::p_names()[i];
    EXPECT_TRUE(same_bits(used.terms(), fresh.terms(), WhippleModel::kNterms)) << "terms after changing " << name;
    const WhippleResult r1 = evaluate(used, x);
    EXPECT_TRUE(r1 == evaluate(fresh, x)) << "results after changing " << name << " by set_parameters";
    result_changes += !(r1 == r0);
    WhippleSystem restored(p0);
    restored.set_parameters(p1);
    restored.set_parameters(p0);
    EXPECT_TRUE(evaluate(restored, x) == r0) << "results after restoring " << name;
  }
  // Every parameter but the wheelbase w changes x' or the outputs at this state (the state's
  // coordinates are held while w moves the front contact, so only the outputs see it).
  EXPECT_GE(result_changes, WhippleModel::kNp - 1);
}

// ---- The C stepper: s->p written between steps ---------------------------------------------

struct StepperDeleter {
  void operator()(bicycle_relax_stepper* s) const { delete s; }
};
using Stepper = std::unique_ptr<bicycle_relax_stepper, StepperDeleter>;

Stepper new_stepper(const double* p) {
  Stepper s(new bicycle_relax_stepper);
  EXPECT_EQ(bicycle_relax_stepper_init(s.get(), p), 0);
  return s;
}

TEST(ParameterTerms, CStepperParameterChangedBetweenStepsEqualsAFreshStepper) {
  constexpr int nx = BikeSys::kN;
  const BikeSys::Params p0 = test::default_params();
  const BikeSys::State x0 = bike_state();
  const double h = 1e-3;
  double in[Bike::kNinputs] = {};
  in[ModelInfo<Bike>::input("T_steer")] = 0.5;
  // A stepper that has stepped with p0 (its terms are p0's).
  Stepper a = new_stepper(p0.data());
  ASSERT_EQ(bicycle_relax_stepper_reset(a.get(), 0.0, x0.data()), 0);
  ASSERT_EQ(bicycle_relax_stepper_step(a.get(), h, in), 0);
  int step_changes = 0;
  for (int i = 0; i < Bike::kNp; ++i) {
    const std::string name = Bike::p_names()[i];
    const double v = changed(p0[i]);
    // A fresh stepper with the changed parameter at a's time and state (copied, not reset:
    // reset would normalise the quaternion again).
    Stepper b = new_stepper(p0.data());
    b->p[i] = v;
    ASSERT_EQ(bicycle_relax_stepper_init(b.get(), b->p), 0);
    b->t = a->t;
    std::memcpy(b->x, a->x, sizeof b->x);
    for (const char* path : {"step", "rates", "outputs"}) {
      Stepper c(new bicycle_relax_stepper(*a));  // a's workspace, terms of p0 included
      Stepper d(new bicycle_relax_stepper(*b));
      c->p[i] = v;
      const std::string what = std::string(path) + " after s->p[" + name + "] changed";
      if (path == std::string("step")) {
        const int sc = bicycle_relax_stepper_step(c.get(), h, in), sd = bicycle_relax_stepper_step(d.get(), h, in);
        EXPECT_EQ(sc, sd) << what;
        EXPECT_TRUE(same_bits(c->x, d->x, nx)) << what;
        EXPECT_EQ(c->t, d->t) << what;
        Stepper e(new bicycle_relax_stepper(*a));  // the same step with p0
        ASSERT_EQ(bicycle_relax_stepper_step(e.get(), h, in), 0);
        step_changes += !same_bits(c->x, e->x, nx);
      } else if (path == std::string("rates")) {
        double rc[nx], rd[nx];
        EXPECT_EQ(bicycle_relax_stepper_rates(c.get(), c->t, c->x, in, rc),
                  bicycle_relax_stepper_rates(d.get(), d->t, d->x, in, rd))
            << what;
        EXPECT_TRUE(same_bits(rc, rd, nx)) << what;
      } else {
        double yc[Bike::kNoutputs], yd[Bike::kNoutputs];
        EXPECT_EQ(bicycle_relax_stepper_outputs(c.get(), in, yc), bicycle_relax_stepper_outputs(d.get(), in, yd))
            << what;
        EXPECT_TRUE(same_bits(yc, yd, Bike::kNoutputs)) << what;
      }
    }
  }
  EXPECT_GT(step_changes, Bike::kNp / 2);  // most parameters change this step
}

TEST(ParameterTerms, CStepperParameterRestoredStepsAsBefore) {
  // p changed for one step and restored: the next step is that of a stepper that never
  // saw the change (the terms follow s->p back).
  const BikeSys::Params p0 = test::default_params();
  const BikeSys::State x0 = bike_state();
  Stepper a = new_stepper(p0.data());
  ASSERT_EQ(bicycle_relax_stepper_reset(a.get(), 0.0, x0.data()), 0);
  Stepper b(new bicycle_relax_stepper(*a));
  a->p[Bike::P::lambda] = changed(p0[Bike::P::lambda]);
  ASSERT_EQ(bicycle_relax_stepper_step(a.get(), 1e-3, nullptr), 0);
  a->p[Bike::P::lambda] = p0[Bike::P::lambda];
  b->t = a->t;
  std::memcpy(b->x, a->x, sizeof b->x);
  ASSERT_EQ(bicycle_relax_stepper_step(a.get(), 1e-3, nullptr), 0);
  ASSERT_EQ(bicycle_relax_stepper_step(b.get(), 1e-3, nullptr), 0);
  EXPECT_TRUE(same_bits(a->x, b->x, BikeSys::kN));
}

}  // namespace
