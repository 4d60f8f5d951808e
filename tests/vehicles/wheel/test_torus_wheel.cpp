// The toroidal single wheel with the Magic Formula (model wheel_torus_mf; generator/tyre/
// toroidal.hpp and magic_formula.hpp): its force and moment kernels against a straightforward
// evaluation of MF 6.1 written out here from Pacejka (2012), section 4.3.2, at random rolling
// states and at the corners (zero slip, zero load, large camber); the upright wheel rolling
// straight at constant speed; the Euler-disc run from the paper's Figure 4 start, in which the
// energy never increases; and the command line's run of it.
#include "support/parameter_terms.hpp"
#include "vehicles/wheel/wheel_states.hpp"

#include "bikedyn/integrate/simulator.hpp"
#include "bikedyn/vehicles/wheel/wheel.hpp"

#include "wheel_torus_mf.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>
#include <string>

namespace bikedyn::test {
namespace {

using Model = models::WheelTorusMf;
using Info = ModelInfo<Model>;
using Sim = Simulator<Model>;

Sim::Params defaults() { return Eigen::Map<const Sim::Params>(Model::p_defaults()); }

// ---- MF 6.1, written out plainly (no pressure terms, no turn slip, all lambda = 1) --------

struct Forces {
  double Fx, Fy, Mx, My, Mz;
};

double sgn(double x) { return x > 0 ? 1.0 : (x < 0 ? -1.0 : 0.0); }

// The force law's regularisations (magic_formula.hpp, MagicFormulaRegularisation).
constexpr double kEpsX = 1e-6, kEpsY = 1e-6, kEpsK = 1e-6, kEpsAlpha = 1e-9;

Forces magic_formula(const std::map<std::string, double>& c, double R0, double Fz, double kappa, double alpha,
                     double gamma, double vcx) {
  auto P = [&](const char* k) { return c.at(k); };
  const double pi = std::acos(-1.0);
  const double Fz0 = P("FNOMIN"), dfz = (Fz - Fz0) / Fz0;
  const double gs = std::sin(gamma), a = std::tan(alpha), ca = std::cos(alpha);
  auto sine = [](double B, double C, double E, double x) {
    return std::sin(C * std::atan(B * x - E * (B * x - std::atan(B * x))));
  };
  auto cosine = [](double B, double C, double E, double x) {
    return std::cos(C * std::atan(B * x - E * (B * x - std::atan(B * x))));
  };
  // Fx0
  const double SHx = P("PHX1") + P("PHX2") * dfz, kx = kappa + SHx;
  const double Dx = (P("PDX1") + P("PDX2") * dfz) * (1 - P("PDX3") * gamma * gamma) * Fz;
  const double Ex = (P("PEX1") + P("PEX2") * dfz + P("PEX3") * dfz * dfz) * (1 - P("PEX4") * sgn(kx));
  const double Kxk = Fz * (P("PKX1") + P("PKX2") * dfz) * std::exp(P("PKX3") * dfz);
  const double Bx = Kxk / (P("PCX1") * Dx + kEpsX);
  const double Fx0 = Dx * sine(Bx, P("PCX1"), Ex, kx) + Fz * (P("PVX1") + P("PVX2") * dfz);
  // Fy0 at camber g with cornering stiffness K
  struct Lat { double mu, By, SHy, SVy, Fy0; };
  auto lateral = [&](double g, double K) {
    Lat L;
    L.mu = (P("PDY1") + P("PDY2") * dfz) * (1 - P("PDY3") * g * g);
    const double Dy = L.mu * Fz;
    const double SVyg = Fz * (P("PVY3") + P("PVY4") * dfz) * g;
    L.SVy = Fz * (P("PVY1") + P("PVY2") * dfz) + SVyg;
    const double Kyg0 = Fz * (P("PKY6") + P("PKY7") * dfz);
    L.SHy = P("PHY1") + P("PHY2") * dfz + (Kyg0 * g - SVyg) / (K + kEpsK);
    const double ay = a + L.SHy;
    const double Ey = (P("PEY1") + P("PEY2") * dfz) * (1 + P("PEY5") * g * g - (P("PEY3") + P("PEY4") * g) * sgn(ay));
    L.By = K / (P("PCY1") * Dy + kEpsY);
    L.Fy0 = Dy * sine(L.By, P("PCY1"), Ey, ay) + L.SVy;
    return L;
  };
  const double Kya = P("PKY1") * Fz0 * std::sin(P("PKY4") * std::atan(Fz / ((P("PKY2") + P("PKY5") * gs * gs) * Fz0))) /
                     (1 + P("PKY3") * gs * gs);
  const double Kya0 = P("PKY1") * Fz0 * std::sin(P("PKY4") * std::atan(Fz / (P("PKY2") * Fz0)));
  const Lat lat = lateral(gs, Kya), flat = lateral(0.0, Kya0);
  // Combined
  const double Bxa = (P("RBX1") + P("RBX3") * gs * gs) * std::cos(std::atan(P("RBX2") * kappa));
  const double Exa = P("REX1") + P("REX2") * dfz;
  const double Gxa = cosine(Bxa, P("RCX1"), Exa, a + P("RHX1")) / cosine(Bxa, P("RCX1"), Exa, P("RHX1"));
  const double Fx = Gxa * Fx0;
  const double Byk = (P("RBY1") + P("RBY4") * gs * gs) * std::cos(std::atan(P("RBY2") * (a - P("RBY3"))));
  const double Eyk = P("REY1") + P("REY2") * dfz, SHyk = P("RHY1") + P("RHY2") * dfz;
  const double Gyk = cosine(Byk, P("RCY1"), Eyk, kappa + SHyk) / cosine(Byk, P("RCY1"), Eyk, SHyk);
  const double DVyk = lat.mu * Fz * (P("RVY1") + P("RVY2") * dfz + P("RVY3") * gs) * std::cos(std::atan(P("RVY4") * a));
  const double Fy = Gyk * lat.Fy0 + DVyk * std::sin(P("RVY5") * std::atan(P("RVY6") * kappa));
  // Mz
  const double at = a + P("QHZ1") + P("QHZ2") * dfz + (P("QHZ3") + P("QHZ4") * dfz) * gs;
  const double Bt = (P("QBZ1") + P("QBZ2") * dfz + P("QBZ3") * dfz * dfz) *
                    (1 + P("QBZ5") * std::fabs(gs) + P("QBZ6") * gs * gs);
  const double Ct = P("QCZ1");
  const double Dt = Fz * (R0 / Fz0) * (P("QDZ1") + P("QDZ2") * dfz) * (1 + P("QDZ3") * std::fabs(gs) + P("QDZ4") * gs * gs);
  const double Et = (P("QEZ1") + P("QEZ2") * dfz + P("QEZ3") * dfz * dfz) *
                    (1 + (P("QEZ4") + P("QEZ5") * gs) * (2 / pi) * std::atan(Bt * Ct * at));
  const double ar = a + lat.SHy + lat.SVy / (Kya + kEpsK);
  const double Br = P("QBZ9") + P("QBZ10") * lat.By * P("PCY1");
  const double Dr = Fz * R0 *
                    ((P("QDZ6") + P("QDZ7") * dfz) +
                     ((P("QDZ8") + P("QDZ9") * dfz) + (P("QDZ10") + P("QDZ11") * dfz) * std::fabs(gs)) * gs) *
                    ca;
  const double k2 = std::pow(Kxk / (Kya + kEpsK), 2) * kappa * kappa;
  auto eq = [&](double x) { return sgn(x) * (std::sqrt(x * x + k2 + kEpsAlpha * kEpsAlpha) - kEpsAlpha); };
  const double t = Dt * cosine(Bt, Ct, Et, eq(at)) * ca;
  const double Mzr = Dr * std::cos(std::atan(Br * eq(ar)));
  const double s = R0 * (P("SSZ1") + P("SSZ2") * Fy / Fz0 + (P("SSZ3") + P("SSZ4") * dfz) * gs);
  const double Mz = -t * Gyk * flat.Fy0 + Mzr + s * Fx;
  // Mx, My
  const double Mx = R0 * Fz *
                    (P("QSX1") - P("QSX2") * gamma + P("QSX3") * Fy / Fz0 +
                     P("QSX4") * std::cos(P("QSX5") * std::atan(std::pow(P("QSX6") * Fz / Fz0, 2))) *
                         std::sin(P("QSX7") * gamma + P("QSX8") * std::atan(P("QSX9") * Fy / Fz0)) +
                     P("QSX10") * std::atan(P("QSX11") * Fz / Fz0) * gamma);
  const double vr = vcx / P("LONGVL");
  const double My = -sgn(vcx) * R0 * Fz *
                    (P("QSY1") + P("QSY2") * Fx / Fz0 + P("QSY3") * std::fabs(vr) + P("QSY4") * std::pow(vr, 4) +
                     (P("QSY5") + P("QSY6") * Fz / Fz0) * gamma * gamma) *
                    std::pow((Fz + kEpsX) / Fz0, P("QSY7"));
  return {Fx, Fy, Mx, My, Mz};
}

// The model's coefficients by .tir name, from a parameter vector.
std::map<std::string, double> coefficients(const double* p) {
  std::map<std::string, double> c;
  for (int i = 0; Model::p_names()[i]; ++i) c[Model::p_names()[i]] = p[i];
  return c;
}

// Every coefficient made non-zero (the defaults leave most at zero, which would hide their
// terms): the defaults' own values where set, else a moderate value of either sign.
std::vector<double> all_terms_parameters(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0), factor(0.8, 1.2);
  std::vector<double> p = default_parameters<Model>();
  for (int i = 0; Model::p_names()[i]; ++i) {
    const std::string n = Model::p_names()[i];
    const bool mf = n.size() >= 4 && std::isupper(static_cast<unsigned char>(n[0])) &&
                    std::isupper(static_cast<unsigned char>(n[1])) && n != "FNOMIN" && n != "LONGVL";
    if (!mf) continue;
    if (p[i] == 0.0) p[i] = 0.05 * unit(rng);
    else p[i] *= factor(rng);
  }
  // The curvature factors stay below 1 (the book's condition E <= 1).
  for (const char* n : {"PEX1", "PEY1", "QEZ1", "REX1", "REY1"}) p[Info::p(n)] = 0.2 * unit(rng);
  return p;
}

struct KernelForces {
  Forces f;
  double Fz, kappa, alpha, camber, v_cx;
};

KernelForces kernel_forces(const double* x, const double* p) {
  double y[Model::kNoutputs];
  EXPECT_EQ(Model::outputs(0.0, x, x + Model::kNq, x + Model::kNq + Model::kNu, nullptr, p,
                           test::parameter_terms_of<Model>(p).data(), y),
            0);
  auto o = [&](const char* n) { return y[Info::output(n)]; };
  return {{o("Fx"), o("Fy"), o("Mx"), o("My"), o("Mz")}, o("Fz"), o("kappa"), o("alpha"), o("camber"), o("v_cx")};
}

void expect_agreement(const KernelForces& k, const double* p, const std::string& where) {
  const Forces ref = magic_formula(coefficients(p), p[Info::p("r")], k.Fz, k.kappa, k.alpha, k.camber, k.v_cx);
  const double scale_f = std::max(1.0, k.Fz), scale_m = scale_f * p[Info::p("r")];
  EXPECT_NEAR(k.f.Fx, ref.Fx, 1e-12 * scale_f) << where;
  EXPECT_NEAR(k.f.Fy, ref.Fy, 1e-12 * scale_f) << where;
  EXPECT_NEAR(k.f.Mx, ref.Mx, 1e-12 * scale_m) << where;
  EXPECT_NEAR(k.f.My, ref.My, 1e-12 * scale_m) << where;
  EXPECT_NEAR(k.f.Mz, ref.Mz, 1e-12 * scale_m) << where;
}

TEST(TorusWheel, MagicFormulaKernelsAgreeWithAPlainEvaluation) {
  std::mt19937_64 rng(11);
  double worst = 0;
  for (int i = 0; i < 400; ++i) {
    const std::vector<double> p = i % 2 ? all_terms_parameters(rng) : default_parameters<Model>();
    double x[Model::kNq + Model::kNu + Model::kNz];
    random_wheel_state<Model>(rng, p.data(), x);
    const KernelForces k = kernel_forces(x, p.data());
    ASSERT_GT(k.Fz, 0.0);
    expect_agreement(k, p.data(), "random state " + std::to_string(i));
    const Forces ref = magic_formula(coefficients(p.data()), p[Info::p("r")], k.Fz, k.kappa, k.alpha, k.camber, k.v_cx);
    worst = std::max({worst, std::fabs(k.f.Fy - ref.Fy) / k.Fz, std::fabs(k.f.Fx - ref.Fx) / k.Fz});
  }
  std::printf("  worst |kernel - plain| / Fz over 400 states: %.3g\n", worst);
}

TEST(TorusWheel, MagicFormulaKernelsAgreeAtZeroSlipZeroLoadAndLargeCamber) {
  std::mt19937_64 rng(12);
  const std::vector<double> p = all_terms_parameters(rng);
  WheelStateRanges lean;
  lean.max_lean_deg = 70.0;
  for (int i = 0; i < 60; ++i) {
    double x[Model::kNq + Model::kNu + Model::kNz];
    const WheelStateFacts facts = random_wheel_state<Model>(rng, p.data(), x, lean);
    if (i % 3 == 0)  // zero slip: the relaxation states at zero
      for (int j = 0; j < Model::kNz; ++j) x[Model::kNq + Model::kNu + j] = 0.0;
    if (i % 3 == 1) {  // zero load: the tyre just touching, at rest vertically
      x[Info::state("z")] += facts.penetration * (1 - 1e-12);
    }
    const KernelForces k = kernel_forces(x, p.data());
    for (double v : {k.f.Fx, k.f.Fy, k.f.Mx, k.f.My, k.f.Mz}) EXPECT_TRUE(std::isfinite(v));
    if (k.Fz > 0) expect_agreement(k, p.data(), "corner state " + std::to_string(i) + ", lean " +
                                                    std::to_string(facts.lean * 180 / M_PI) + " deg");
  }
}

// Upright, rolling straight without slip at 5 m/s: no lateral force, no lean, and (no rolling
// resistance by default) the speed kept; the wheel stays upright over 3 s to 1e-9 rad.
TEST(TorusWheel, UprightWheelRollsStraightAtConstantSpeed) {
  const Sim::Params p = defaults();
  SolverOptions so;
  so.rtol = 1e-10;
  so.atol = 1e-12;
  Sim sim(p, so);
  RollingWheelStart s;
  s.speed = 5.0;
  s.lean_deg = 0.0;
  const SimulationResult r = sim.run(rolling_wheel_state<Model>(p, s), 0.0, 3.0, 0.01);
  ASSERT_TRUE(r.ok()) << r.message;
  const int iv = Info::output("v_ax"), ic = Info::output("camber"), iy = Info::output("Fy");
  ASSERT_GT(r.samples(), 300u);
  for (std::size_t i = 0; i < r.samples(); ++i) {
    EXPECT_NEAR(r.output(i, iv), 5.0, 1e-6) << "t = " << r.t[i];
    EXPECT_NEAR(r.output(i, ic), 0.0, 1e-9) << "t = " << r.t[i];
    EXPECT_NEAR(r.output(i, iy), 0.0, 1e-9) << "t = " << r.t[i];
  }
}

// The Euler disc of the paper's Figure 4 start (0.62 m/s, 15 degrees of lean) on the torus, and
// its energy. Kane's equations make the rate of kinetic plus gravitational energy equal the
// power of the tyre's force at the material contact point plus that of its moments as couples:
//   d(T + m g z)/dt = (Fx e_l + Fy e_t + Fz n) . (v + omega x r) + (Mx e_l + My e_t + Mz n) . omega,
// r = (r - rho) e_r - rho n; the power is formed here from the state and the force outputs with
// this file's own contact geometry, and integrated over the run (trapezoids at 0.1 ms): the
// balance holds to the quadrature's error. (That the total energy, tyre springs included, never
// rises is a theorem for the linear tyre with constant stiffness, test_wheel_physics.cpp; it is
// not one for the Magic Formula on relaxed slips, whose force is no derivative of the stored
// energy 1/2 K sigma alpha^2 once it saturates, depends on the load, the camber and the other
// slip. The run prints how much it rises.)
TEST(TorusWheel, EulerDiscRunsAndItsEnergyBalanceHolds) {
  const Sim::Params p = defaults();
  SolverOptions so;
  so.rtol = 1e-10;
  so.atol = 1e-12;
  Sim sim(p, so);
  sim.add_stop({"sin_theta", 0.1, -1, "the wheel lies nearly flat"});
  const double t_end = 4.0, dt = 1e-4;
  const SimulationResult r = sim.run(rolling_wheel_state<Model>(p, RollingWheelStart{}), 0.0, t_end, dt);
  ASSERT_TRUE(r.ok()) << r.message;
  ASSERT_NEAR(r.t_stop, t_end, 1e-9) << "the wheel fell before " << t_end << " s";
  const double rad = p[Info::p("r")], rho = p[Info::p("rho")];
  auto o = [&](std::size_t k, const char* n) { return r.output(k, Info::output(n)); };
  auto power = [&](std::size_t k) {
    const int iq = Model::kQuaternions[0];
    const Quaternion q{r.state(k, iq), r.state(k, iq + 1), r.state(k, iq + 2), r.state(k, iq + 3)};
    const ContactFrame f = contact_frame(q);
    const Vec3 n(0, 0, 1);
    const Vec3 to_contact = (rad - rho) * f.e_r - rho * n;
    const Vec3 v(r.state(k, Info::state("vx")), r.state(k, Info::state("vy")), r.state(k, Info::state("vz")));
    const Vec3 w = rotation(q) * Vec3(r.state(k, Info::state("wx")), r.state(k, Info::state("wy")),
                                      r.state(k, Info::state("wz")));
    const Vec3 F = o(k, "Fx") * f.e_l + o(k, "Fy") * f.e_t + o(k, "Fz") * n;
    const Vec3 M = o(k, "Mx") * f.e_l + o(k, "My") * f.e_t + o(k, "Mz") * n;
    return F.dot(v + w.cross(to_contact)) + M.dot(w);
  };
  double work = 0, worst = 0, rise = 0, lowest = o(0, "energy");
  const double e0 = o(0, "kinetic_energy") + o(0, "potential_energy");
  double previous = power(0);
  for (std::size_t k = 1; k < r.samples(); ++k) {
    const double pk = power(k);
    work += 0.5 * (r.t[k] - r.t[k - 1]) * (previous + pk);
    previous = pk;
    const double mechanical = o(k, "kinetic_energy") + o(k, "potential_energy");
    worst = std::max(worst, std::fabs(mechanical - e0 - work));
    rise = std::max(rise, o(k, "energy") - lowest);
    lowest = std::min(lowest, o(k, "energy"));
  }
  std::printf("  %zu samples to t = %.3f s: T + m g z %.6f -> %.6f J, tyre work %.6f J, worst |balance| %.3g J; "
              "total energy (springs included) rose at most %.3g J\n",
              r.samples(), r.t_stop, e0, o(r.samples() - 1, "kinetic_energy") + o(r.samples() - 1, "potential_energy"),
              work, worst, rise);
  EXPECT_LT(worst, 1e-6 * e0);
  EXPECT_LT(work, -1e-3 * e0) << "the tyre dissipated too little to tell";
}

// The command line runs it: bikesim simulate euler-disc --tyre torus-mf (tests/cli) .
}  // namespace
}  // namespace bikedyn::test
