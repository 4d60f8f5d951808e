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
//
// The model `motorcycle_rider` is the motorcycle with the rider's upper body U as a fifth body,
// hinged to the rear frame B about an axis parallel to B's x axis through the saddle hinge
// (xL, zL), leaning phiL relative to B (positive to the right), held by a passive spring
// k_lean and damper c_lean and driven by the rider's lean torque T_lean (on U, reaction on B).
// The benchmark's rear-frame parameters keep their meaning (the whole rear frame with the whole
// rider); the upper body (mU, xU, zU, IU..) is given at phiL = 0 and subtracted from them by the
// parallel-axis theorem, so at phiL = 0 B and U together are the benchmark's rear frame.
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

// Which machine make_bicycle builds: the tyred bicycle, the motorcycle, or the motorcycle with
// a leaning rider.
enum class Machine { kBicycle, kMotorcycle, kMotorcycleRider };

ModelDefinition make_bicycle(tyre::SlipVariant variant, const std::string& name,
                             Machine machine = Machine::kBicycle) {
  const bool motorcycle = machine != Machine::kBicycle;
  const bool rider = machine == Machine::kMotorcycleRider;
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
  // The rider's upper body: its lean relative to the rear frame, last in q and in u.
  ex phiL = 0, phiL_rate = 0;
  if (rider) {
    phiL = R.coordinate("phiL", "rad", "rider upper-body lean relative to the rear frame, positive to the right");
    phiL_rate = R.speed("phiL_rate", "rad/s", "rider upper-body lean rate relative to the rear frame");
  }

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
  const ex T_lean = rider ? ex(R.input("T_lean", "N*m",
                                       "rider's lean torque on the upper body about the hinge axis, positive "
                                       "leaning it right (reaction on the rear frame)"))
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
  // The rider's upper body, at phiL = 0 in the benchmark's axes. The defaults are assumed
  // values, not a literature set: 40 kg of the benchmark rider (trunk, head and arms, about
  // the usual 55-60 % of body mass) with its hip on the saddle at (0.2, -0.9), the trunk
  // inclined 40 degrees forward, its centre of mass 0.3 m from the hip, and the inertia of a
  // slender body (1.4 kg m^2 across, 0.4 along the trunk) turned by that inclination. With
  // them the remaining rear frame (45 kg) has principal moments 1.3, 4.3, 5.0 kg m^2.
  ex mU = 0, xU = 0, zU = 0, IUxx = 0, IUyy = 0, IUzz = 0, IUxz = 0, xL = 0, zL = 0, k_lean = 0, c_lean = 0;
  if (rider) {
    mU = R.parameter("mU", "kg", "rider upper-body mass, part of mB (assumed default)", 40.0,
                     ParameterRange::positive());
    xU = R.parameter("xU", "m", "rider upper-body centre of mass at phiL = 0, x (benchmark axes; assumed default)",
                     0.39);
    zU = R.parameter("zU", "m", "rider upper-body centre of mass at phiL = 0, z (benchmark axes; assumed default)",
                     -1.13);
    IUxx = R.parameter("IUxx", "kg*m^2", "rider upper-body inertia about its centre of mass, xx (benchmark axes; "
                       "assumed default)", 1.0, ParameterRange::non_negative());
    IUyy = R.parameter("IUyy", "kg*m^2", "rider upper-body inertia, yy (assumed default)", 1.4,
                       ParameterRange::non_negative());
    IUzz = R.parameter("IUzz", "kg*m^2", "rider upper-body inertia, zz (assumed default)", 0.8,
                       ParameterRange::non_negative());
    IUxz = R.parameter("IUxz", "kg*m^2", "rider upper-body inertia, xz (benchmark sign and axes; assumed default)",
                       0.5);
    xL = R.parameter("xL", "m", "rider lean hinge point (saddle), x (benchmark axes; assumed default)", 0.2);
    zL = R.parameter("zL", "m", "rider lean hinge point (saddle), z (benchmark axes; assumed default)", -0.9);
    k_lean = R.parameter("k_lean", "N*m/rad", "rider lean stiffness between upper body and rear frame (assumed "
                         "default)", 1000.0, ParameterRange::non_negative());
    c_lean = R.parameter("c_lean", "N*m*s/rad", "rider lean damping between upper body and rear frame (assumed "
                         "default)", 40.0, ParameterRange::non_negative());
  }

  // ---- Kinematics ------------------------------------------------------------------------
  const Vec3 omega_B(wx, wy, wz);
  const Mat3 R_NB = mech::quaternion_rotation(qw, qx, qy, qz);
  const Vec3 v_B(vx, vy, vz);
  const auto qrate = mech::quaternion_rate(qw, qx, qy, qz, omega_B);
  const Vec3 centre_rate = R_NB * v_B;
  std::vector<ex> qdot{centre_rate[0], centre_rate[1], centre_rate[2], qrate[0], qrate[1],
                       qrate[2], qrate[3], delta_rate, omegaR, omegaF};
  if (rider) qdot.push_back(phiL_rate);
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

  // ---- The rider's upper body ----------------------------------------------------------------
  // U leans phiL about B's x axis (positive to the right is a positive rotation about x forward
  // in these axes too). The remaining rear frame is the benchmark's rear frame less U, by the
  // parallel-axis theorem in the benchmark's axes: with d the offset of a centre of mass from
  // the whole rear frame's, a mass m adds m (dz^2, dx^2 + dz^2, dx^2) to (xx, yy, zz) and
  // -m dx dz to the xz product.
  Frame U("U", B, mech::rotation_x(phiL), Vec3(phiL_rate, 0, 0));
  const Vec3 r_hinge(xL, 0, -zL - rR);
  const Vec3 r_hinge_Ucom(xU - xL, 0, -(zU - zL));  // in U, fixed
  const Vector w_U = mech::angular_velocity(U);
  const Vector v_Ucom = point_velocity(r_hinge) + mech::cross(w_U, Vector(U, r_hinge_Ucom));
  const Vec3 p_Ucom = position(Vector(B, r_hinge) + Vector(U, r_hinge_Ucom));
  ex m_rear = mB, x_rear = xB, z_rear = zB, I_rear_xx = IBxx, I_rear_yy = IByy, I_rear_zz = IBzz, I_rear_xz = IBxz;
  Vec3 r_rear = r_Bcom, p_rear = p_Bcom;
  Vector v_rear = v_Bcom;
  if (rider) {
    m_rear = mB - mU;
    x_rear = (mB * xB - mU * xU) / m_rear;
    z_rear = (mB * zB - mU * zU) / m_rear;
    const ex dUx = xU - xB, dUz = zU - zB, drx = x_rear - xB, drz = z_rear - zB;
    I_rear_xx = IBxx - IUxx - mU * dUz * dUz - m_rear * drz * drz;
    I_rear_yy = IByy - IUyy - mU * (dUx * dUx + dUz * dUz) - m_rear * (drx * drx + drz * drz);
    I_rear_zz = IBzz - IUzz - mU * dUx * dUx - m_rear * drx * drx;
    I_rear_xz = IBxz - IUxz + mU * dUx * dUz + m_rear * drx * drz;
    r_rear = Vec3(x_rear, 0, -z_rear - rR);
    p_rear = position(Vector(B, r_rear));
    v_rear = point_velocity(r_rear);
  }

  // ---- Bodies ----------------------------------------------------------------------------
  auto body = [&](const char* nm, const Frame& f, const ex& m, const Mat3& I, const Vec3& pos,
                  const Vector& vel) { return mech::RigidBody{nm, &f, m, I, Vector(N, pos), vel, Vec3(), false}; };
  mech::RigidBody rear_frame =
      body("B", B, m_rear, benchmark_inertia(I_rear_xx, I_rear_yy, I_rear_zz, I_rear_xz), p_rear, v_rear);
  mech::RigidBody upper_body = body("U", U, mU, benchmark_inertia(IUxx, IUyy, IUzz, IUxz), p_Ucom, v_Ucom);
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
  std::vector<const mech::RigidBody*> bodies{&rear_frame, &rear_wheel, &front_frame, &front_wheel};
  if (rider) bodies.push_back(&upper_body);
  for (const auto* b : bodies) {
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
  if (rider) {
    // The hinge: the rider's torque, the lean spring and damper, about the hinge axis (B's x,
    // U's x) in the sense of phiL, on U and its reaction on B.
    const ex T_hinge = T_lean - k_lean * phiL - c_lean * phiL_rate;
    kane.add_torque(w_U, Vector(B, Vec3(T_hinge, 0, 0)));
    kane.add_torque(w_B, Vector(B, Vec3(-T_hinge, 0, 0)));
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
  for (const auto* b : bodies) potential += b->mass * g * b->com_position.c[2];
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
  if (!rider) {
    def.outputs.push_back(
        {"energy", "J", "total energy: kinetic + gravity + tyre springs", kinetic + potential + springs});
  } else {
    const ex lean_spring = GiNaC::numeric(1, 2) * k_lean * phiL * phiL;
    def.outputs.push_back({"lean_spring_energy", "J", "energy in the rider's lean spring", lean_spring});
    def.outputs.push_back({"energy", "J", "total energy: kinetic + gravity + tyre springs + lean spring",
                           kinetic + potential + springs + lean_spring});
  }
  if (motorcycle) {
    def.outputs.push_back({"MzR", "N*m", "rear tyre aligning moment about the road normal", cR.horizontal.Mz});
    def.outputs.push_back({"MzF", "N*m", "front tyre aligning moment about the road normal", cF.horizontal.Mz});
    def.outputs.push_back({"drag", "N", "aerodynamic drag", drag});
    def.outputs.push_back({"lift", "N", "aerodynamic lift", lift});
  }
  if (rider) {
    def.outputs.push_back({"rider_lean", "rad", "rider upper-body lean relative to the rear frame, positive to the right",
                           phiL});
    def.outputs.push_back({"rider_lean_rate", "rad/s", "d(rider_lean)/dt", phiL_rate});
  }

  // Motion cueing: acceleration, specific force and angular velocity/acceleration of the
  // rear frame at the rider-head point, in B's components, for given accelerations u' = a.
  // With the rider's upper body the head rides on U: the same signals in U's axes (the
  // rider's, B's at phiL = 0), the head point (xP, zP) given at phiL = 0.
  {
    const Vec3 r_hinge_head(xP - xL, 0, -(zP - zL));  // in U, fixed (rider only)
    const Vector v_head = rider ? mech::express(point_velocity(r_hinge) + mech::cross(w_U, Vector(U, r_hinge_head)), U)
                                : point_velocity(r_head);
    const Vector acc = dt(v_head, true);
    GiNaC::exmap to_a;
    const auto a = R.auxiliary(static_cast<int>(R.size(SymbolKind::kSpeed)));
    for (std::size_t i = 0; i < a.size(); ++i) to_a[R.speed_rate(static_cast<int>(i))] = a[i];
    const Mat3 R_N_head = rider ? R_NB * mech::rotation_x(phiL) : R_NB;
    const Vec3 gravity_B = mech::transpose(R_N_head) * Vec3(0, 0, -g);
    const Vec3 accel = subs(acc.c, to_a);
    // The head frame's angular velocity in its own components; their time derivative is its
    // angular acceleration in the same components (omega x omega = 0).
    const Vec3 w_head = rider ? w_U.c : Vec3(wx, wy, wz);
    const Vec3 alpha = subs(Vec3(dt(w_head[0]), dt(w_head[1]), dt(w_head[2])), to_a);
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
      const Vec3 head_position =
          rider ? position(Vector(B, r_hinge) + Vector(U, r_hinge_head)) : position(Vector(B, r_head));
      const Vec3 head_velocity = mech::express(v_head, N).c;
      const char* const axis[3] = {"x", "y", "z"};
      const char* const b_axis[3] = {"rear-frame x axis (forward)", "rear-frame y axis (left)",
                                     "rear-frame z axis (up)"};
      const char* const u_axis[3] = {"upper-body x axis (forward)", "upper-body y axis (left)",
                                     "upper-body z axis (up)"};
      const std::string body_name = rider ? "upper-body" : "rear-frame";
      const char* const own_axis[3] = {"own x axis (forward)", "own y axis (left)", "own z axis (up)"};
      const char* const n_axis[3] = {"road x", "road y (left)", "road z (up)"};
      for (int i = 0; i < 3; ++i)
        def.head_cues.push_back({std::string("f") + axis[i], "m/s^2",
                                 std::string("head specific force (acceleration - gravity) along the ") +
                                     (rider ? u_axis[i] : b_axis[i]),
                                 accel[i] - gravity_B[i]});
      for (int i = 0; i < 3; ++i)
        def.head_cues.push_back({std::string("w") + axis[i], "rad/s",
                                 body_name + " angular velocity about its " + own_axis[i], w_head[i]});
      for (int i = 0; i < 3; ++i)
        def.head_cues.push_back({std::string("alpha") + axis[i], "rad/s^2",
                                 body_name + " angular acceleration about its " + own_axis[i], alpha[i]});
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
           rider ? "Motion-cueing signals at the rider-head point (xP, zP at phiL = 0), which rides on the "
                   "rider's upper body, for accelerations u' = a: specific force = acceleration - gravity "
                   "[m/s^2] (0-2), angular velocity [rad/s] (3-5) and angular acceleration [rad/s^2] (6-8) of "
                   "the upper body, all in upper-body axes (x forward, y left, z up; the rear frame's at phiL = "
                   "0); head position [m] (9-11) and velocity [m/s] (12-14) in road axes (x, y, z up)."
                 : "Motion-cueing signals at the rider-head point (xP, zP) for accelerations u' = a: specific "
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
  if (rider) {
    def.tunable_parameters.insert({"k_lean", "c_lean"});
    def.title = std::string("Motorcycle with a leaning rider: the Whipple topology on toroidal tyres, ") +
                tyre::variant_name(variant);
    def.description =
        "The motorcycle with the rider's upper body as a fifth rigid body, hinged to the rear frame about "
        "an axis parallel to its x axis through the saddle hinge (xL, zL): lean phiL relative to the rear "
        "frame (positive to the right), a passive lean spring k_lean and damper c_lean, and the rider's "
        "lean torque T_lean as an input (on the upper body, reaction on the rear frame). The benchmark's "
        "rear-frame parameters are the whole rear frame with the whole rider; the upper body (mU, xU, zU, "
        "IU..) is given at phiL = 0 and subtracted by the parallel-axis theorem. The head point rides on "
        "the upper body. Axes x forward, y left, z up; parameters under the benchmark's names and axes.";
    def.notes.push_back(
        "The upper-body parameters (mU, xU, zU, IUxx, IUyy, IUzz, IUxz, xL, zL, k_lean, c_lean) default to "
        "assumed values for the benchmark's rider (see the README, Motorcycle), not a literature set.");
  }
  return def;
}

}  // namespace

ModelDefinition make_bicycle_relax() { return make_bicycle(tyre::SlipVariant::kRelaxation, "bicycle_relax"); }
BIKEGEN_REGISTER_MODEL(bicycle_relax, make_bicycle_relax);

ModelDefinition make_motorcycle() {
  return make_bicycle(tyre::SlipVariant::kRelaxation, "motorcycle", Machine::kMotorcycle);
}
BIKEGEN_REGISTER_MODEL(motorcycle, make_motorcycle);

ModelDefinition make_motorcycle_rider() {
  return make_bicycle(tyre::SlipVariant::kRelaxation, "motorcycle_rider", Machine::kMotorcycleRider);
}
BIKEGEN_REGISTER_MODEL(motorcycle_rider, make_motorcycle_rider);

}  // namespace bikegen::models
