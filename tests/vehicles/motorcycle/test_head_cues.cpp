// The motorcycle's rider-head cueing signals (the head_cues kernel, generator/models/bicycle.cpp;
// core/head_cues.hpp; the C stepper's motorcycle_stepper_head_cues), checked against what they
// mean rather than against the kernel:
//   - along a CVODE run (a steer-torque pulse at 10 m/s), the central difference of the head's
//     road-frame velocity, rotated into the rear frame's axes, minus gravity is the specific
//     force; the central difference of the orientation gives the angular velocity, of the
//     angular velocity the angular acceleration, of the position the velocity; each error falls
//     as h^2;
//   - at rest upright the specific force is g along the road normal, in the rear frame's axes,
//     and nothing turns;
//   - in a steady turn (a rigid rotation about the vertical), the angular velocity is the yaw
//     rate resolved in the leaned frame, the specific force is the centripetal acceleration of
//     the head's velocity minus gravity, and the ratio of its lateral to its vertical component
//     is the lean less the tilt of the resultant at the head's radius;
//   - the plain-C stepper's cueing signals equal the C++ stepper's to round-off (that neither
//     allocates in the loop: test_head_cues_allocations.cpp, an executable of its own, which the
//     sanitizer build leaves out as it does every allocation-counting one).
#include "bikedyn/core/head_cues.hpp"
#include "bikedyn/integrate/realtime_stepper.hpp"
#include "bikedyn/integrate/simulator.hpp"
#include "bikedyn/vehicles/bicycle/bicycle_turn.hpp"
#include "vehicles/motorcycle/motorcycle_machine.hpp"

#include "motorcycle.hpp"
#include "motorcycle_stepper.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cstring>
#include <string>
#include <cmath>
#include <cstdio>
#include <vector>

using namespace bikedyn;
using test::Moto;
using test::MotoSys;
using Cue = Moto::Cue;
using X = Moto::X;
using P = Moto::P;
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

namespace {

constexpr int kNcue = MOTORCYCLE_HEAD_CUE_COUNT_;
constexpr double kDeg = M_PI / 180.0;

Mat3 rotation_of(const double* x) {  // R_NB: rear-frame components to road components
  return Eigen::Quaterniond(x[X::qw], x[X::qx], x[X::qy], x[X::qz]).normalized().toRotationMatrix();
}
Vec3 cue3(const std::vector<double>& c, int first) { return Vec3(c[first], c[first + 1], c[first + 2]); }

// The head point's velocity in road axes from the state alone (not the kernel): the rear wheel
// centre's velocity plus w x r, r = (xP, 0, -zP - rR) in the rear frame (benchmark axes flipped).
Vec3 head_velocity_from_state(const double* x, const MotoSys::Params& p) {
  const Vec3 v(x[X::vx], x[X::vy], x[X::vz]), w(x[X::wx], x[X::wy], x[X::wz]);
  const Vec3 r(p[P::xP], 0.0, -p[P::zP] - p[P::rR]);
  return rotation_of(x) * (v + w.cross(r));
}

std::vector<double> cues_at(MotoSys& sys, double t, const double* x) {
  std::vector<double> c(kNcue);
  const int s = head_cues(sys, t, x, c.data());
  EXPECT_EQ(s, 0) << sys.last_error();
  return c;
}

// A smooth steer-torque pulse (sin^2, continuous with its first derivative) on top of the drive
// torque that holds the speed against drag.
struct Pulse {
  double drive = 0, amplitude = 4.0, start = 0.1, length = 0.3;
  double steer(double t) const {
    if (t <= start || t >= start + length) return 0.0;
    const double s = std::sin(M_PI * (t - start) / length);
    return amplitude * s * s;
  }
};

}  // namespace

TEST(MotorcycleHeadCues, FiniteDifferencesOfACvodeRunGiveTheSignals) {
  SolverOptions tight;
  tight.rtol = 1e-12;
  tight.atol = 1e-13;
  const MotoSys::Params p = test::motorcycle_test_params();
  Simulator<Moto> sim(p, tight);
  const SteadyState st = upright_steady_state(sim.system(), 10.0);
  Pulse pulse;
  pulse.drive = st.drive_torque;
  sim.system().set_inputs([&pulse](double t, const double*, double* in) {
    in[Moto::In::T_steer] = pulse.steer(t);
    in[Moto::In::T_drive] = pulse.drive;
  });
  const double dt = 2.5e-4, t_end = 1.2;
  const SimulationResult r = sim.run(st.x, 0.0, t_end, dt);
  ASSERT_TRUE(r.ok()) << r.message;
  const std::size_t n = r.samples();
  ASSERT_GT(n, 4000u);
  MotoSys& sys = sim.system();
  std::vector<std::vector<double>> c(n);
  double peak_roll = 0, peak_f = 0, peak_w = 0, peak_alpha = 0, peak_v = 0;
  for (std::size_t k = 0; k < n; ++k) {
    c[k] = cues_at(sys, r.t[k], &r.x[k * r.n_state]);
    peak_roll = std::max(peak_roll, std::fabs(r.output(k, ModelInfo<Moto>::output("roll"))));
    const Vec3 g_free = cue3(c[k], Cue::fx) - rotation_of(&r.x[k * r.n_state]).transpose() * Vec3(0, 0, p[P::g]);
    peak_f = std::max(peak_f, g_free.norm());  // the specific force's change from rest
    peak_w = std::max(peak_w, cue3(c[k], Cue::wx).norm());
    peak_alpha = std::max(peak_alpha, cue3(c[k], Cue::alphax).norm());
    peak_v = std::max(peak_v, cue3(c[k], Cue::vx).norm());
  }
  // The run is a real manoeuvre: a lean of several degrees and accelerations of a fraction of g.
  std::printf("pulse %.1f N m at 10 m/s: peak roll %.2f deg, |f - g| %.3f m/s^2, |w| %.3f rad/s, |alpha| %.3f rad/s^2\n",
              pulse.amplitude, peak_roll / kDeg, peak_f, peak_w, peak_alpha);
  EXPECT_GT(peak_roll, 2.0 * kDeg);
  EXPECT_GT(peak_f, 0.3);

  // Central differences with steps h = m dt; errors relative to each signal's peak.
  struct Err { double f = 0, w = 0, alpha = 0, v = 0; };
  auto errors = [&](int m) {
    Err e;
    const double h = m * dt;
    for (std::size_t k = m; k + m < n; ++k) {
      const double* xm = &r.x[(k - m) * r.n_state];
      const double* xp = &r.x[(k + m) * r.n_state];
      const double* x0 = &r.x[k * r.n_state];
      const Mat3 R = rotation_of(x0);
      const Vec3 a_road = (cue3(c[k + m], Cue::vx) - cue3(c[k - m], Cue::vx)) / (2 * h);
      const Vec3 f_fd = R.transpose() * (a_road - Vec3(0, 0, -p[P::g]));
      e.f = std::max(e.f, (f_fd - cue3(c[k], Cue::fx)).norm());
      // R^T R' = [w]x, from the two neighbours' orientations.
      const Mat3 W = R.transpose() * (rotation_of(xp) - rotation_of(xm)) / (2 * h);
      const Vec3 w_fd(0.5 * (W(2, 1) - W(1, 2)), 0.5 * (W(0, 2) - W(2, 0)), 0.5 * (W(1, 0) - W(0, 1)));
      e.w = std::max(e.w, (w_fd - cue3(c[k], Cue::wx)).norm());
      // The angular velocity's components are the rear frame's, so its rate is theirs too.
      const Vec3 alpha_fd = (cue3(c[k + m], Cue::wx) - cue3(c[k - m], Cue::wx)) / (2 * h);
      e.alpha = std::max(e.alpha, (alpha_fd - cue3(c[k], Cue::alphax)).norm());
      const Vec3 v_fd = (cue3(c[k + m], Cue::x) - cue3(c[k - m], Cue::x)) / (2 * h);
      e.v = std::max(e.v, (v_fd - cue3(c[k], Cue::vx)).norm());
    }
    e.f /= peak_f;
    e.w /= peak_w;
    e.alpha /= peak_alpha;
    e.v /= peak_v;
    return e;
  };
  const Err e4 = errors(4), e2 = errors(2), e1 = errors(1);
  for (const auto& [m, e] : {std::pair<int, Err>{4, e4}, {2, e2}, {1, e1}})
    std::printf("h = %.2e s: specific force %.3e, angular velocity %.3e, angular acceleration %.3e, velocity %.3e "
                "(of their peaks)\n",
                m * dt, e.f, e.w, e.alpha, e.v);
  std::printf("ratios per halving (4 for h^2): f %.2f %.2f, w %.2f %.2f, alpha %.2f %.2f, v %.2f %.2f\n", e4.f / e2.f,
              e2.f / e1.f, e4.w / e2.w, e2.w / e1.w, e4.alpha / e2.alpha, e2.alpha / e1.alpha, e4.v / e2.v, e2.v / e1.v);
  // Second order: a halving divides each error by about 4.
  for (double ratio : {e4.f / e2.f, e2.f / e1.f, e4.w / e2.w, e2.w / e1.w, e4.alpha / e2.alpha, e2.alpha / e1.alpha,
                       e4.v / e2.v, e2.v / e1.v}) {
    EXPECT_GT(ratio, 3.5);
    EXPECT_LT(ratio, 4.5);
  }
  EXPECT_LT(e1.f, 1e-3);
  EXPECT_LT(e1.w, 1e-4);
  EXPECT_LT(e1.v, 1e-5);
}

TEST(MotorcycleHeadCues, AtRestUprightTheHeadFeelsGravityAlongTheRoadNormal) {
  MotoSys sys(test::motorcycle_test_params());
  const SteadyState st = upright_steady_state(sys, 0.0);
  ASSERT_LT(st.residual, 1e-9);
  const auto& p = sys.parameters();
  // At two headings: the heading changes nothing in the rear frame's axes.
  for (double yaw : {0.0, 0.7}) {
    MotoSys::State x = st.x;
    const Eigen::Quaterniond q0(x[X::qw], x[X::qx], x[X::qy], x[X::qz]);
    const Eigen::Quaterniond q = Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Vec3::UnitZ())) * q0;
    x[X::qw] = q.w();
    x[X::qx] = q.x();
    x[X::qy] = q.y();
    x[X::qz] = q.z();
    const std::vector<double> c = cues_at(sys, 0.0, x.data());
    const Vec3 expected = rotation_of(x.data()).transpose() * Vec3(0, 0, p[P::g]);
    const double df = (cue3(c, Cue::fx) - expected).norm();
    const double w = cue3(c, Cue::wx).norm(), alpha = cue3(c, Cue::alphax).norm(), v = cue3(c, Cue::vx).norm();
    // The head's place: the rear wheel centre plus R r in road axes.
    const Vec3 r_head(p[P::xP], 0.0, -p[P::zP] - p[P::rR]);
    const Vec3 pos = Vec3(x[X::x], x[X::y], x[X::z]) + rotation_of(x.data()) * r_head;
    const double dpos = (cue3(c, Cue::x) - pos).norm();
    std::printf("at rest, yaw %.1f rad: f = (%.3e, %.3e, %.17g) m/s^2, |f - g n| %.2e, |w| %.1e, |alpha| %.1e, "
                "|v| %.1e, head at (%.4f, %.4f, %.4f) m (|d| %.1e), steady residual %.1e\n",
                yaw, c[Cue::fx], c[Cue::fy], c[Cue::fz], df, w, alpha, v, c[Cue::x], c[Cue::y], c[Cue::z], dpos,
                st.residual);
    // The accelerations are the steady state's residual (1e-12 or so): g to round-off.
    EXPECT_LT(df, 1e-10 * p[P::g]);
    EXPECT_EQ(w, 0.0);
    EXPECT_LT(alpha, 1e-10);
    EXPECT_EQ(v, 0.0);
    EXPECT_LT(dpos, 1e-15);
    EXPECT_NEAR(c[Cue::z], -p[P::zP] + (x[X::z] - p[P::rR]), 5e-3);  // about 1.6 m up, tyres compressed
  }
}

TEST(MotorcycleHeadCues, InASteadyTurnTheSignalsAreARigidRotationAboutTheVertical) {
  MotoSys sys(test::motorcycle_test_params());
  const auto& p = sys.parameters();
  for (double v : {6.0, 12.0})
    for (double lean : {10.0, 30.0}) {
      auto solver = bicycle_turn_solver(sys, v);
      TurnSpec spec;
      spec.speed = v;
      spec.lean = lean * kDeg;
      const SteadyTurn t = solver.solve(spec);
      ASSERT_LT(t.relative_residual, 1e-12);
      sys.set_inputs([&t](double, const double*, double* in) {
        for (int i = 0; i < Moto::kNinputs; ++i) in[i] = t.inputs[i];
      });
      const std::vector<double> c = cues_at(sys, 0.0, t.state.data());
      const Mat3 R = rotation_of(t.state.data());
      // Yaw positive to the right is a rotation about the downward vertical.
      const Vec3 Omega(0, 0, -t.yaw_rate);
      const Vec3 w_expected = R.transpose() * Omega;
      const Vec3 v_head = head_velocity_from_state(t.state.data(), p);
      const Vec3 f_expected = R.transpose() * (Omega.cross(v_head) + Vec3(0, 0, p[P::g]));
      const double dw = (cue3(c, Cue::wx) - w_expected).norm() / std::fabs(t.yaw_rate);
      const double df = (cue3(c, Cue::fx) - f_expected).norm() / p[P::g];
      const double dv = (cue3(c, Cue::vx) - v_head).norm() / v;
      // The effective lean: the specific force's angle from the rear frame's z axis, positive
      // when it points to the rider's left (y). The head's centripetal acceleration r |v_h| is
      // normal to its velocity, which is off the heading by the head's sideslip beta (the rear
      // wheel's plus r xP / v); its part across the heading, r |v_h| cos(beta) = r (v_h . heading),
      // tilts the resultant with gravity by atan(r v_h.heading / g) from the vertical, and the
      // rider, leaned by phi, feels it at phi less that tilt (exactly so at zero pitch).
      const double effective = std::atan2(c[Cue::fy], c[Cue::fz]);
      const Vec3 heading = Vec3(R(0, 0), R(1, 0), 0.0).normalized();
      const double tilt = std::atan(std::fabs(t.yaw_rate) * v_head.dot(heading) / p[P::g]);
      const double lean_rear = t.lean;
      std::printf("v %4.1f lean %4.1f: yaw rate %.4f rad/s, w = (%.5f, %.5f, %.5f) rad/s (|dw| %.1e of r), "
                  "f = (%.4f, %.4f, %.4f) m/s^2 (|f|/g %.4f, |df| %.1e of g), effective lean %.4f deg = lean - tilt %.4f deg "
                  "(diff %.1e rad), |alpha| %.1e\n",
                  v, lean, t.yaw_rate, c[Cue::wx], c[Cue::wy], c[Cue::wz], dw, c[Cue::fx], c[Cue::fy], c[Cue::fz],
                  cue3(c, Cue::fx).norm() / p[P::g], df,
                  effective / kDeg, (lean_rear - tilt) / kDeg, effective - (lean_rear - tilt),
                  cue3(c, Cue::alphax).norm());
      EXPECT_LT(dw, 1e-12);
      EXPECT_LT(df, 1e-10);
      EXPECT_LT(dv, 1e-13);
      EXPECT_LT(cue3(c, Cue::alphax).norm(), 1e-9);
      // The pitch is a few milliradians, so the lateral/vertical ratio is that of the plane
      // normal to the rear frame's x axis to O(pitch^2).
      EXPECT_NEAR(effective, lean_rear - tilt, 1e-4);
      // Leaned as the turn needs, the rider feels the force nearly along the frame's plane.
      EXPECT_LT(std::fabs(effective), 0.15 * lean * kDeg);
    }
}

TEST(MotorcycleHeadCues, CStepperCuesEqualTheCxxStepperCues) {
  const MotoSys::Params p = test::motorcycle_test_params();
  MotoSys sys(p);
  const SteadyState st = upright_steady_state(sys, 10.0);
  RealTimeStepper<MotoSys> cxx(MotoSys{p});
  ASSERT_TRUE(cxx.reset(st.x));
  static motorcycle_stepper s;
  ASSERT_EQ(motorcycle_stepper_init(&s, p.data()), 0);
  ASSERT_EQ(motorcycle_stepper_reset(&s, 0.0, st.x.data()), 0);
  Pulse pulse;
  pulse.drive = st.drive_torque;
  const double h = 1e-3;
  // The two steppers integrate apart (their linear solves round differently; test_c_stepper
  // bounds how far their states drift), and the cues amplify a state difference through the
  // stiff tyres: a 1e-16 m difference of a wheel's height moves the pitch acceleration by
  // about kz / I times it. So the cue functions are compared at the same state, the C
  // stepper's, after every step of the run: the C++ cues of the C stepper's state and the
  // held inputs, against the C stepper's own. The cues of the two separate runs are
  // reported beside them.
  std::vector<double> peak(kNcue, 0.0), worst(kNcue, 0.0), apart(kNcue, 0.0);
  for (int k = 0; k < 2000; ++k) {
    double in[Moto::kNinputs] = {0, 0, 0, 0};
    in[Moto::In::T_steer] = pulse.steer(k * h);
    in[Moto::In::T_drive] = pulse.drive;
    ASSERT_EQ(cxx.step(h, in), 0) << cxx.last_error();
    ASSERT_EQ(motorcycle_stepper_step(&s, h, in), 0);
    std::vector<double> cc(kNcue), cs(kNcue), c_at_s(kNcue);
    ASSERT_EQ(cxx.head_cues(cc.data()), 0) << cxx.last_error();
    ASSERT_EQ(motorcycle_stepper_head_cues(&s, in, cs.data()), 0);
    // The C++ stepper's system holds this step's inputs.
    ASSERT_EQ(bikedyn::head_cues(cxx.system(), s.t, s.x, c_at_s.data()), 0) << cxx.last_error();
    for (int i = 0; i < kNcue; ++i) {
      peak[i] = std::max(peak[i], std::fabs(cc[i]));
      worst[i] = std::max(worst[i], std::fabs(c_at_s[i] - cs[i]));
      apart[i] = std::max(apart[i], std::fabs(cc[i] - cs[i]));
    }
  }
  double largest = 0, largest_apart = 0;
  for (int i = 0; i < kNcue; ++i) {
    const double scale = std::max(peak[i], 1.0);  // the peak, or 1 SI unit if smaller
    largest = std::max(largest, worst[i] / scale);
    largest_apart = std::max(largest_apart, apart[i] / scale);
    EXPECT_LT(worst[i] / scale, 1e-12) << Moto::head_cues_names()[i];
  }
  std::printf("C against C++ cues at the C stepper's state over 2000 steps of the pulse: largest difference %.2e "
              "of its size (of the two separate runs: %.2e)\n",
              largest, largest_apart);
  // The state is unchanged by asking, and bad arguments are refused.
  const double t_before = s.t, x0_before = s.x[0];
  double c[kNcue];
  EXPECT_EQ(motorcycle_stepper_head_cues(&s, nullptr, c), 0);
  EXPECT_EQ(s.t, t_before);
  EXPECT_EQ(s.x[0], x0_before);
  EXPECT_EQ(motorcycle_stepper_head_cues(nullptr, nullptr, c), -2);
  EXPECT_EQ(motorcycle_stepper_head_cues(&s, nullptr, nullptr), -2);
  const double bad[Moto::kNinputs] = {std::nan(""), 0, 0, 0};
  EXPECT_EQ(motorcycle_stepper_head_cues(&s, bad, c), -2);
}

TEST(MotorcycleHeadCues, TablesNameEverySignalWithItsUnit) {
  ASSERT_EQ(kNcue, 15);
  const char* units[5] = {"m/s^2", "rad/s", "rad/s^2", "m", "m/s"};
  for (int i = 0; i < kNcue; ++i) {
    ASSERT_NE(Moto::head_cues_names()[i], nullptr);
    EXPECT_STREQ(Moto::head_cues_units()[i], units[i / 3]) << Moto::head_cues_names()[i];
    EXPECT_GT(std::string(Moto::head_cues_descriptions()[i]).size(), 10u);
  }
  EXPECT_EQ(Moto::head_cues_names()[kNcue], nullptr);
  EXPECT_STREQ(Moto::head_cues_names()[Cue::fz], "fz");
  EXPECT_STREQ(Moto::head_cues_names()[Cue::vz], "vz");
}

// The cues follow a parameter change at once (the parameter terms, "Parameter terms" in
// motorcycle.h, are never stale): through OdeSystem::set_parameters, and through s->p of the
// C stepper written between calls, each equals bit for bit the cues of a system or stepper
// made fresh with the changed parameters. Each parameter on its own, so a term that misses
// one of its parameters shows; most of them change the cues, so the comparison can fail.
TEST(MotorcycleHeadCues, CuesFollowEveryParameterChange) {
  const MotoSys::Params p0 = test::motorcycle_test_params();
  MotoSys sys0(p0);
  const SteadyState st = upright_steady_state(sys0, 10.0);
  MotoSys::State x = st.x;
  x[X::wx] = 0.2;
  x[X::delta] = 0.02;
  auto same = [](const double* a, const double* b) { return std::memcmp(a, b, sizeof(double) * kNcue) == 0; };
  // (sys0 is not the reference: the steady-state search leaves its inputs set.)
  MotoSys used(p0);
  double c0[kNcue];
  ASSERT_EQ(head_cues(used, 0.0, x.data(), c0), 0) << used.last_error();
  static motorcycle_stepper a;
  ASSERT_EQ(motorcycle_stepper_init(&a, p0.data()), 0);
  ASSERT_EQ(motorcycle_stepper_reset(&a, 0.0, x.data()), 0);
  double ca0[kNcue];
  ASSERT_EQ(motorcycle_stepper_head_cues(&a, nullptr, ca0), 0);
  int changes = 0;
  for (int i = 0; i < Moto::kNp; ++i) {
    const std::string name = Moto::p_names()[i];
    MotoSys::Params p1 = p0;
    p1[i] = p0[i] != 0.0 ? p0[i] * 1.01 : 1e-3;
    used.set_parameters(p1);
    MotoSys fresh(p1);
    double cu[kNcue], cf[kNcue];
    const int su = head_cues(used, 0.0, x.data(), cu), sf = head_cues(fresh, 0.0, x.data(), cf);
    EXPECT_EQ(su, sf) << name;
    EXPECT_TRUE(same(cu, cf)) << "C++ cues after set_parameters of " << name;
    changes += !same(cu, c0);
    // The C stepper: a copy of one whose terms are p0's, its p changed in place.
    static motorcycle_stepper b, d;
    b = a;
    b.p[i] = p1[i];
    ASSERT_EQ(motorcycle_stepper_init(&d, p1.data()), 0);
    ASSERT_EQ(motorcycle_stepper_reset(&d, 0.0, x.data()), 0);
    double cb[kNcue], cd[kNcue];
    EXPECT_EQ(motorcycle_stepper_head_cues(&b, nullptr, cb), motorcycle_stepper_head_cues(&d, nullptr, cd)) << name;
    EXPECT_TRUE(same(cb, cd)) << "C stepper cues after s->p[" << name << "] changed";
    used.set_parameters(p0);
  }
  double cr[kNcue];
  ASSERT_EQ(head_cues(used, 0.0, x.data(), cr), 0);
  EXPECT_TRUE(same(cr, c0)) << "C++ cues after the parameters were restored";
  EXPECT_GT(changes, Moto::kNp / 2);
  std::printf("parameters that change the cues at this state: %d of %d\n", changes, Moto::kNp);
}
