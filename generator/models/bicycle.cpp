// The Whipple bicycle of the benchmark (Meijaard, Papadopoulos, Ruina, Schwab 2007) with
// the wheel paper's tyre model at both wheels instead of rolling constraints: the rear
// frame with rider B is a free body, the front frame H turns on the steer axis, each
// wheel turns on its axle, and the road acts on the wheels only through the tyres.
//
// Axes (inertial N and rear frame B): x forward, y to the left, z up; the road is z = 0.
// The benchmark's axes are x forward, y right, z down, so a benchmark point (x, y, z) is
// (x, -y, -z) here and the benchmark's products of inertia IBxz, IHxz change sign. Angles
// reported as outputs (roll, steer, pitch, yaw) keep the benchmark's signs: roll and
// steer positive to the right, pitch nose-up, yaw to the right.
//
// Coordinates: position of the rear wheel centre (x, y, z), unit quaternion of B
// (no orientation locks: leaning to the ground and any heading are fine), steer angle
// delta (the benchmark's), wheel angles thetaR, thetaF. Speeds: velocity of the rear
// wheel centre and angular velocity of B, both in B's components, steer rate, and the
// wheel spin rates relative to their frames. The wheels are axisymmetric, so their
// inertia is written in their carrier frame and the wheel angles never enter the
// dynamics; position in the plane and heading do not either (flat road).
//
// The same construction with what a motorcycle adds is the model `motorcycle`: toroidal tyres
// (crown radius rho, tyre/toroidal.hpp) with the linear law and its pneumatic trail (the
// aligning moment Mz = -tp Fy), a steering damper, aerodynamic drag and lift at a centre of
// pressure on the rear frame, and a torque on the front wheel (braking) beside the rear one.
// With rho = tp = 0, no damper and no air (its defaults) it is the tyred bicycle, term for term.
#include "core/nonsmooth.hpp"

#include <cmath>
#include "models/model_file.hpp"
#include "models/benchmark_parameters.hpp"
#include "models/models.hpp"
#include "tyre/tyre.hpp"
#include "tyre/tyre_parameters.hpp"

namespace bikegen::models {

namespace {

// The remark this model adds to the benchmark's parameters that depend on the axes they
// are given in (its own axes are z up).
std::string axes_remark(benchmark::Parameter p) {
  switch (p) {
    case benchmark::kXB: case benchmark::kZB: case benchmark::kIBxx: case benchmark::kIBxz:
    case benchmark::kXH: case benchmark::kZH: case benchmark::kIHxx: case benchmark::kIHxz:
      return "benchmark axes";
    default:
      return "";
  }
}

Mat3 benchmark_inertia(const ex& xx, const ex& yy, const ex& zz, const ex& xz) {
  // Benchmark axes (x, y, z) -> (x, -y, -z): the xz product keeps its place, flips sign.
  Mat3 I = Mat3::diagonal(xx, yy, zz);
  I(0, 2) = -xz;
  I(2, 0) = -xz;
  return I;
}

ModelDefinition make_bicycle(tyre::SlipVariant variant, const std::string& name, bool motorcycle = false) {
  auto reg = std::make_shared<SymbolRegistry>();
  SymbolRegistry& R = *reg;
  using benchmark::value;

  // ---- Coordinates and speeds --------------------------------------------------------
  const ex x = R.coordinate("x", "m", "rear wheel centre, x");
  const ex y = R.coordinate("y", "m", "rear wheel centre, y (to the left)");
  const ex z = R.coordinate("z", "m", "rear wheel centre height", value(benchmark::kRR));
  const ex qw = R.coordinate("qw", "-", "rear frame orientation quaternion, scalar part", 1.0);
  const ex qx = R.coordinate("qx", "-", "rear frame orientation quaternion, x part");
  const ex qy = R.coordinate("qy", "-", "rear frame orientation quaternion, y part");
  const ex qz = R.coordinate("qz", "-", "rear frame orientation quaternion, z part");
  const ex delta = R.coordinate("delta", "rad", "steer angle, positive to the right (benchmark sign)");
  const ex thetaR = R.coordinate("thetaR", "rad", "rear wheel angle relative to the rear frame");
  const ex thetaF = R.coordinate("thetaF", "rad", "front wheel angle relative to the front frame");
  const ex vx = R.speed("vx", "m/s", "rear wheel centre velocity along the rear frame's x axis");
  const ex vy = R.speed("vy", "m/s", "rear wheel centre velocity along the rear frame's y axis");
  const ex vz = R.speed("vz", "m/s", "rear wheel centre velocity along the rear frame's z axis");
  const ex wx = R.speed("wx", "rad/s", "rear frame angular velocity about its x axis");
  const ex wy = R.speed("wy", "rad/s", "rear frame angular velocity about its y axis");
  const ex wz = R.speed("wz", "rad/s", "rear frame angular velocity about its z axis");
  const ex delta_rate = R.speed("delta_rate", "rad/s", "steer rate");
  const ex omegaR = R.speed("omegaR", "rad/s", "rear wheel spin rate relative to the rear frame");
  const ex omegaF = R.speed("omegaF", "rad/s", "front wheel spin rate relative to the front frame");

  tyre::SlipStates stR, stF;
  if (variant == tyre::SlipVariant::kRelaxation) {
    stR = tyre::declare_slip_states(R, "R", "rear tyre");
    stF = tyre::declare_slip_states(R, "F", "front tyre");
  }

  // ---- Inputs --------------------------------------------------------------------------
  const ex T_steer = R.input("T_steer", "N*m", "steer torque on the front frame, positive steering right");
  const ex F_saddle = R.input("F_saddle", "N", "lateral force at the saddle point, positive to the right");
  const ex T_drive = R.input("T_drive", "N*m", "drive torque on the rear wheel, positive forward");
  const ex T_front = motorcycle ? ex(R.input("T_front", "N*m", "torque on the front wheel, positive forward (negative brakes)"))
                                : ex(0);

  // ---- Parameters: the benchmark's 25 and g, under its names ---------------------------
  // (models/benchmark_parameters.cpp declares them, in the benchmark's axes.)
  const auto [w, c, lambda, g, rR, mR, IRxx, IRyy, xB, zB, mB, IBxx, IByy, IBzz, IBxz, xH, zH, mH, IHxx, IHyy,
              IHzz, IHxz, rF, mF, IFxx, IFyy] = benchmark::declare(R, axes_remark);
  // The tyres (tyre/tyre_parameters.cpp) at the static load of each wheel; the motorcycle's
  // are toroidal with a pneumatic trail, both zero by default (a machine's file sets them).
  auto make_tyre = [&](const char* suffix, const char* which, double radius, double load,
                       const tyre::SlipStates& st, const ex& r) {
    const tyre::KnifeEdgeLinearDefaults d = tyre::data::at_static_load(radius, load);
    if (!motorcycle) return tyre::knife_edge_linear_tyre(R, suffix, which, variant, d, st, r);
    tyre::ToroidalLinearDefaults t;
    t.radius = radius;
    t.crown_radius = 0.0;
    t.force_law = d.force_law;
    t.force_law.aligning_moment = true;
    t.force_law.pneumatic_trail = 0.0;
    t.slip = d.slip;
    return tyre::toroidal_linear_tyre(R, suffix, which, variant, t, st, r);
  };
  const tyre::Tyre tyre_R = make_tyre("R", "rear", value(benchmark::kRR), benchmark::rear_static_load(), stR, rR);
  const tyre::Tyre tyre_F = make_tyre("F", "front", value(benchmark::kRF), benchmark::front_static_load(), stF, rF);
  // The saddle and the rider's head default to the rear frame's centre of mass (the head
  // 0.7 m above it).
  const double xB0 = value(benchmark::kXB), zB0 = value(benchmark::kZB);
  const ex xS = R.parameter("xS", "m", "saddle point (lateral force), x (benchmark axes)", xB0);
  const ex zS = R.parameter("zS", "m", "saddle point (lateral force), z (benchmark axes)", zB0);
  const ex xP = R.parameter("xP", "m", "rider-head point for motion cueing, x (benchmark axes)", xB0);
  const ex zP = R.parameter("zP", "m", "rider-head point for motion cueing, z (benchmark axes)", zB0 - 0.7);
  // The motorcycle's steering damper and air (off by default: zero damping and areas).
  ex c_steer = 0, rho_air = 0, CdA = 0, ClA = 0, xA = 0, zA = 0;
  if (motorcycle) {
    c_steer = R.parameter("c_steer", "N*m*s/rad", "steering damper: torque -c_steer delta' on the front frame",
                          0.0, ParameterRange::non_negative());
    rho_air = R.parameter("rho_air", "kg/m^3", "air density (ISA sea level)", 1.225, ParameterRange::positive());
    CdA = R.parameter("CdA", "m^2", "drag area: drag = rho_air/2 CdA V^2 against the heading", 0.0,
                      ParameterRange::non_negative());
    ClA = R.parameter("ClA", "m^2", "lift area: lift = rho_air/2 ClA V^2 upwards", 0.0);
    xA = R.parameter("xA", "m", "aerodynamic centre of pressure, x (benchmark axes)", xB0);
    zA = R.parameter("zA", "m", "aerodynamic centre of pressure, z (benchmark axes)", zB0);
  }

  // ---- Kinematics ------------------------------------------------------------------------
  const Vec3 omega_B(wx, wy, wz);
  const Mat3 R_NB = mech::quaternion_rotation(qw, qx, qy, qz);
  const Vec3 v_B(vx, vy, vz);
  const auto qrate = mech::quaternion_rate(qw, qx, qy, qz, omega_B);
  const Vec3 centre_rate = R_NB * v_B;
  std::vector<ex> qdot{centre_rate[0], centre_rate[1], centre_rate[2], qrate[0], qrate[1],
                       qrate[2], qrate[3], delta_rate, omegaR, omegaF};
  mech::TimeDerivative dt(R, qdot);

  Frame N("N");
  Frame B("B", N, R_NB, omega_B);
  // A: fixed in B with its z axis up along the steer axis; H turns about it. Positive
  // delta steers right, a negative rotation about the upward axis.
  Frame A("A", B, mech::rotation_y(-lambda), Vec3());
  Frame H("H", A, mech::rotation_z(-delta), Vec3(0, 0, -delta_rate));
  const Mat3 R_BA = mech::rotation_y(-lambda);
  auto in_A = [&](const Vec3& v_in_B) { return mech::transpose(R_BA) * v_in_B; };

  // Points, relative to the rear wheel centre, in B (benchmark point (x, 0, z) is
  // (x, 0, -z) here, and the rear wheel centre is at height rR in the reference pose).
  const Vec3 r_Bcom(xB, 0, -zB - rR);
  const Vec3 r_axis(w + c, 0, -rR);  // where the steer axis meets the road, reference pose
  const Vec3 r_saddle(xS, 0, -zS - rR);
  const Vec3 r_head(xP, 0, -zP - rR);
  const Vec3 r_pressure(xA, 0, -zA - rR);
  // From the steer-axis point, fixed in H (H = A in the reference pose).
  const Vec3 r_axis_Hcom = in_A(Vec3(xH - w - c, 0, -zH));
  const Vec3 r_axis_F = in_A(Vec3(-c, 0, rF));

  const Vector v_R(B, v_B);
  const Vector w_B = mech::angular_velocity(B);
  const Vector w_H = mech::angular_velocity(H);
  auto point_velocity = [&](const Vec3& r_in_B) { return v_R + mech::cross(w_B, Vector(B, r_in_B)); };
  const Vector v_axis = point_velocity(r_axis);
  const Vector v_Bcom = point_velocity(r_Bcom);
  const Vector v_Hcom = v_axis + mech::cross(w_H, Vector(H, r_axis_Hcom));
  const Vector v_F = v_axis + mech::cross(w_H, Vector(H, r_axis_F));
  const Vector v_saddle = point_velocity(r_saddle);

  const Vec3 O_R(x, y, z);
  auto position = [&](const Vector& from_rear_centre) { return O_R + mech::express(from_rear_centre, N).c; };
  const Vec3 p_Bcom = position(Vector(B, r_Bcom));
  const Vec3 p_F = position(Vector(B, r_axis) + Vector(H, r_axis_F));
  const Vec3 p_Hcom = position(Vector(B, r_axis) + Vector(H, r_axis_Hcom));

  // ---- Bodies ----------------------------------------------------------------------------
  auto body = [&](const char* nm, const Frame& f, const ex& m, const Mat3& I, const Vec3& pos,
                  const Vector& vel) { return mech::RigidBody{nm, &f, m, I, Vector(N, pos), vel, Vec3(), false}; };
  mech::RigidBody rear_frame = body("B", B, mB, benchmark_inertia(IBxx, IByy, IBzz, IBxz), p_Bcom, v_Bcom);
  mech::RigidBody rear_wheel = body("R", B, mR, Mat3::diagonal(IRxx, IRyy, IRxx), O_R, v_R);
  rear_wheel.spins = true;
  rear_wheel.spin_omega = omega_B + Vec3(0, omegaR, 0);
  const Mat3 I_H_in_B = benchmark_inertia(IHxx, IHyy, IHzz, IHxz);
  mech::RigidBody front_frame = body("H", H, mH, mech::transpose(R_BA) * I_H_in_B * R_BA, p_Hcom, v_Hcom);
  mech::RigidBody front_wheel = body("F", H, mF, Mat3::diagonal(IFxx, IFyy, IFxx), p_F, v_F);
  front_wheel.spins = true;
  front_wheel.spin_omega = H.omega() + Vec3(0, omegaF, 0);

  // ---- Tyres -----------------------------------------------------------------------------
  const tyre::WheelMotion motion_R{O_R, mech::express(v_R, N).c, R_NB * Vec3(0, 1, 0),
                                   mech::express(Vector(B, rear_wheel.spin_omega), N).c};
  const tyre::WheelMotion motion_F{p_F, mech::express(v_F, N).c,
                                   mech::express(Vector(H, Vec3(0, 1, 0)), N).c,
                                   mech::express(Vector(H, front_wheel.spin_omega), N).c};
  const tyre::TyreContact cR = tyre_R.contact(motion_R, dt);
  const tyre::TyreContact cF = tyre_F.contact(motion_F, dt);

  // ---- Kane's equations ----------------------------------------------------------------
  mech::KaneMethod kane(R, dt);
  for (const auto* b : {&rear_frame, &rear_wheel, &front_frame, &front_wheel}) {
    kane.add_body(*b);
    kane.add_force(b->com_velocity, Vector(N, Vec3(0, 0, -b->mass * g)));
  }
  kane.add_force(Vector(N, cR.kinematics.v_s), Vector(N, cR.force));
  kane.add_force(Vector(N, cF.kinematics.v_s), Vector(N, cF.force));
  kane.add_force(v_saddle, Vector(B, Vec3(0, -F_saddle, 0)));
  // Steer torque: on H about the downward steer axis (positive delta), reaction on B.
  kane.add_torque(w_H, Vector(H, Vec3(0, 0, -T_steer)));
  kane.add_torque(w_B, Vector(H, Vec3(0, 0, T_steer)));
  // Drive torque: on the rear wheel about its axle, reaction on B.
  kane.add_torque(Vector(B, rear_wheel.spin_omega), Vector(B, Vec3(0, T_drive, 0)));
  kane.add_torque(w_B, Vector(B, Vec3(0, -T_drive, 0)));
  const Vec3 heading_dir(R_NB(0, 0), R_NB(1, 0), 0);
  ex drag = 0, lift = 0;
  if (motorcycle) {
    // The tyres' aligning moments: couples on the wheels.
    kane.add_torque(Vector(B, rear_wheel.spin_omega), Vector(N, cR.moment));
    kane.add_torque(Vector(H, front_wheel.spin_omega), Vector(N, cF.moment));
    // Front wheel torque (brake): on the front wheel about its axle, reaction on H.
    kane.add_torque(Vector(H, front_wheel.spin_omega), Vector(H, Vec3(0, T_front, 0)));
    kane.add_torque(w_H, Vector(H, Vec3(0, -T_front, 0)));
    // Steering damper: -c_steer delta' about the steer axis in the sense of T_steer, on H and B.
    kane.add_torque(w_H, Vector(H, Vec3(0, 0, c_steer * delta_rate)));
    kane.add_torque(w_B, Vector(H, Vec3(0, 0, -c_steer * delta_rate)));
    // Air: V is the centre of pressure's speed along the heading (the horizontal projection
    // of B's x axis); drag rho/2 CdA V|V| against the heading, lift rho/2 ClA V^2 up.
    const Vec3 v_cp = mech::express(point_velocity(r_pressure), N).c;
    const ex heading_norm = sqrt(mech::dot(heading_dir, heading_dir));
    const ex V = mech::dot(v_cp, heading_dir) / heading_norm;
    const ex q = GiNaC::numeric(1, 2) * rho_air;
    drag = q * CdA * V * nabs(V);
    lift = q * ClA * V * V;
    const Vec3 air = (-drag / heading_norm) * heading_dir + Vec3(0, 0, lift);
    kane.add_force(point_velocity(r_pressure), Vector(N, air));
  }
  const mech::KaneEquations eq = kane.equations();

  ModelDefinition def = definition_of(name, reg, eq, qdot);
  def.title = std::string("Whipple benchmark bicycle with tyres at both wheels, ") + tyre::variant_name(variant);
  def.description =
      "The four-body Whipple bicycle of the benchmark (Meijaard et al. 2007) without rolling "
      "constraints: a free rear frame with rider, a front frame on the tilted steer axis, two "
      "knife-edge wheels, and the wheel paper's linear tyre model at both contacts. Axes x "
      "forward, y left, z up; parameters under the benchmark's names and axes.";
  def.source_file = "generator/models/bicycle.cpp";
  for (const auto& e : cR.state_rates) def.state_rates.push_back(e);
  for (const auto& e : cF.state_rates) def.state_rates.push_back(e);
  def.quaternions = {3};
  def.notes = {
      "Benchmark axes are x forward, y right, z down; a benchmark point (x, y, z) is (x, -y, -z) "
      "here. Outputs roll, steer, pitch and yaw keep the benchmark's signs.",
      "The quaternion is assumed to have unit norm; the runtime keeps it on the unit sphere.",
  };

  // ---- Outputs ------------------------------------------------------------------------------
  // Orientation of B as yaw psi (about z up), roll phi, pitch theta: R_NB = Rz Rx Ry.
  const ex R20 = R_NB(2, 0), R21 = R_NB(2, 1), R22 = R_NB(2, 2), R01 = R_NB(0, 1), R11 = R_NB(1, 1);
  const ex roll = atan2(R21, sqrt(R20 * R20 + R22 * R22));
  const ex pitch_up = atan2(R20, R22);   // benchmark sign: nose up
  const ex yaw_right = atan2(R01, R11);  // benchmark sign: to the right
  const ex forward_speed = mech::dot(centre_rate, heading_dir) / sqrt(mech::dot(heading_dir, heading_dir));

  ex potential = 0;
  for (const auto* b : {&rear_frame, &rear_wheel, &front_frame, &front_wheel})
    potential += b->mass * g * b->com_position.c[2];
  const ex kinetic = kane.kinetic_energy();
  const ex springs = cR.spring_energy + cF.spring_energy;

  def.outputs = {
      {"roll", "rad", "roll (lean) angle of the rear frame, positive to the right", roll},
      {"steer", "rad", "steer angle, positive to the right", delta},
      {"yaw", "rad", "heading of the rear frame, positive to the right", yaw_right},
      {"pitch", "rad", "pitch of the rear frame, nose up positive", pitch_up},
      {"roll_rate", "rad/s", "d(roll)/dt", dt(roll)},
      {"steer_rate", "rad/s", "d(steer)/dt", delta_rate},
      {"yaw_rate", "rad/s", "d(yaw)/dt", dt(yaw_right)},
      {"forward_speed", "m/s", "rear wheel centre speed along the heading", forward_speed},
  };
  auto tyre_outputs = [&](const tyre::TyreContact& cc, const std::string& s, const std::string& which) {
    const tyre::ContactKinematics& k = cc.kinematics;
    def.outputs.push_back({"Fx" + s, "N", which + " longitudinal tyre force", cc.horizontal.Fx});
    def.outputs.push_back({"Fy" + s, "N", which + " lateral tyre force", cc.horizontal.Fy});
    def.outputs.push_back({"Fz" + s, "N", which + " normal load", cc.normal.Fz});
    def.outputs.push_back({"kappa" + s, "-", which + " longitudinal slip", cc.slip.kappa});
    def.outputs.push_back({"alpha" + s, "rad", which + " slip angle", cc.slip.alpha});
    def.outputs.push_back({"v_cx" + s, "m/s", which + " contact-point propagation speed", k.v_cx});
    def.outputs.push_back({"v_sx" + s, "m/s", which + " longitudinal slip velocity", k.v_sx});
    def.outputs.push_back({"v_sy" + s, "m/s", which + " lateral slip velocity", k.v_sy});
    def.outputs.push_back({"camber" + s, "rad", which + " camber angle", cc.slip.camber});
    def.outputs.push_back({"sin_theta" + s, "-", which + " wheel |n x e_s| (0: lying flat)", k.sin_theta});
    def.outputs.push_back({"height" + s, "m", which + " contact point height above the road", k.height});
    def.outputs.push_back({"x_contact" + s, "m", which + " contact point, x", (s == "R" ? O_R : p_F)[0] + k.r[0]});
    def.outputs.push_back({"y_contact" + s, "m", which + " contact point, y", (s == "R" ? O_R : p_F)[1] + k.r[1]});
  };
  tyre_outputs(cR, "R", "rear");
  tyre_outputs(cF, "F", "front");
  def.outputs.push_back({"kinetic_energy", "J", "kinetic energy", kinetic});
  def.outputs.push_back({"potential_energy", "J", "gravitational potential energy", potential});
  def.outputs.push_back({"spring_energy", "J", "energy in the tyres' springs", springs});
  def.outputs.push_back({"energy", "J", "total energy: kinetic + gravity + tyre springs", kinetic + potential + springs});
  if (motorcycle) {
    def.outputs.push_back({"MzR", "N*m", "rear tyre aligning moment about the road normal", cR.horizontal.Mz});
    def.outputs.push_back({"MzF", "N*m", "front tyre aligning moment about the road normal", cF.horizontal.Mz});
    def.outputs.push_back({"drag", "N", "aerodynamic drag", drag});
    def.outputs.push_back({"lift", "N", "aerodynamic lift", lift});
  }

  // Motion cueing: acceleration, specific force and angular velocity/acceleration of the
  // rear frame at the rider-head point, in B's components, for given accelerations u' = a.
  {
    const Vector v_head = point_velocity(r_head);
    const Vector acc = dt(v_head, true);
    GiNaC::exmap to_a;
    const auto a = R.auxiliary(static_cast<int>(R.size(SymbolKind::kSpeed)));
    for (std::size_t i = 0; i < a.size(); ++i) to_a[R.speed_rate(static_cast<int>(i))] = a[i];
    const Vec3 gravity_B = mech::transpose(R_NB) * Vec3(0, 0, -g);
    const Vec3 accel = subs(acc.c, to_a);
    const Vec3 alpha = subs(Vec3(dt(wx), dt(wy), dt(wz)), to_a);
    if (!motorcycle) {
      codegen::KernelArray arr;
      arr.name = "head";
      arr.description = "head-point motion";
      arr.rows = 12;
      arr.entries = {accel[0], accel[1], accel[2],
                     accel[0] - gravity_B[0], accel[1] - gravity_B[1], accel[2] - gravity_B[2],
                     wx, wy, wz, alpha[0], alpha[1], alpha[2]};
      arr.row_names = {"ax", "ay", "az", "fx", "fy", "fz", "wx", "wy", "wz", "alphax", "alphay", "alphaz"};
      def.extra_kernels.push_back(
          {"head_motion",
           "Rider-head point motion in rear-frame axes (x forward, y left, z up) for accelerations "
           "u' = a: acceleration [m/s^2] (0-2), specific force = acceleration - gravity (3-5), "
           "angular velocity [rad/s] (6-8), angular acceleration [rad/s^2] (9-11).",
           {arr},
           true});
    } else {
      // What a motion platform's washout filter reads (specific force and angular velocity
      // in the rider's axes, B's) and what its visuals read (the head's place and velocity
      // on the road, N's axes). The specific force is what an accelerometer at the head
      // fixed in B would read: a - g, with a the point's acceleration in N.
      const Vec3 head_position = position(Vector(B, r_head));
      const Vec3 head_velocity = mech::express(v_head, N).c;
      const char* const axis[3] = {"x", "y", "z"};
      const char* const b_axis[3] = {"rear-frame x axis (forward)", "rear-frame y axis (left)",
                                     "rear-frame z axis (up)"};
      const char* const own_axis[3] = {"own x axis (forward)", "own y axis (left)", "own z axis (up)"};
      const char* const n_axis[3] = {"road x", "road y (left)", "road z (up)"};
      for (int i = 0; i < 3; ++i)
        def.head_cues.push_back({std::string("f") + axis[i], "m/s^2",
                                 std::string("head specific force (acceleration - gravity) along the ") + b_axis[i],
                                 accel[i] - gravity_B[i]});
      const ex w_B_[3] = {wx, wy, wz};
      for (int i = 0; i < 3; ++i)
        def.head_cues.push_back({std::string("w") + axis[i], "rad/s",
                                 std::string("rear-frame angular velocity about its ") + own_axis[i], w_B_[i]});
      for (int i = 0; i < 3; ++i)
        def.head_cues.push_back({std::string("alpha") + axis[i], "rad/s^2",
                                 std::string("rear-frame angular acceleration about its ") + own_axis[i], alpha[i]});
      for (int i = 0; i < 3; ++i)
        def.head_cues.push_back({axis[i], "m", std::string("head position, ") + n_axis[i], head_position[i]});
      for (int i = 0; i < 3; ++i)
        def.head_cues.push_back({std::string("v") + axis[i], "m/s", std::string("head velocity, ") + n_axis[i],
                                 head_velocity[i]});
      codegen::KernelArray arr;
      arr.name = "cues";
      arr.description = "head cueing signals, in the order of the head_cues tables";
      arr.rows = static_cast<int>(def.head_cues.size());
      for (const auto& c : def.head_cues) {
        arr.entries.push_back(c.expr);
        arr.row_names.push_back(c.name);
      }
      def.extra_kernels.push_back(
          {"head_cues",
           "Motion-cueing signals at the rider-head point (xP, zP) for accelerations u' = a: specific "
           "force = acceleration - gravity [m/s^2] (0-2), angular velocity [rad/s] (3-5) and angular "
           "acceleration [rad/s^2] (6-8) of the rear frame, all in rear-frame axes (x forward, y left, z "
           "up); head position [m] (9-11) and velocity [m/s] (12-14) in road axes (x, y, z up).",
           {arr},
           true});
    }
  }
  // Tunable in an FMU: the tyres' force laws and the saddle and head points.
  for (const char* s : {"R", "F"})
    for (const char* name : {"kz", "cz", "Ck", "Ckn", "Ca", "Can", "Cg", "sk", "sa"})
      def.tunable_parameters.insert(std::string(name) + s);
  def.tunable_parameters.insert({"xS", "zS", "xP", "zP"});
  if (motorcycle) {
    def.tunable_parameters.insert({"tpR", "tpF", "c_steer", "rho_air", "CdA", "ClA", "xA", "zA"});
    def.title = std::string("Motorcycle: the Whipple topology on toroidal tyres, ") + tyre::variant_name(variant);
    def.description =
        "The tyred Whipple bicycle with what a motorcycle adds: toroidal tyres of crown radius rhoR, "
        "rhoF with the linear law and a pneumatic trail (aligning moment -tp Fy), a steering damper, "
        "aerodynamic drag and lift at a centre of pressure on the rear frame, and a front wheel torque "
        "(brake) beside the rear drive torque. Its defaults are the benchmark bicycle's with rho = tp = "
        "0, no damper and no air: the tyred bicycle bicycle_relax, to round-off; a machine's parameter "
        "file gives a motorcycle. Axes x forward, y left, z up; parameters under the benchmark's names and axes.";
    def.notes.push_back(
        "No literature motorcycle parameter set ships with the model yet: the defaults are the benchmark "
        "bicycle's (see the README, Motorcycle).");
  }
  return def;
}

}  // namespace

ModelDefinition make_bicycle_relax() { return make_bicycle(tyre::SlipVariant::kRelaxation, "bicycle_relax"); }
BIKEGEN_REGISTER_MODEL(bicycle_relax, make_bicycle_relax);

ModelDefinition make_motorcycle() { return make_bicycle(tyre::SlipVariant::kRelaxation, "motorcycle", true); }
BIKEGEN_REGISTER_MODEL(motorcycle, make_motorcycle);

}  // namespace bikegen::models
