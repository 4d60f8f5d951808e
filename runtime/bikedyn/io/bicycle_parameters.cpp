#include "bikedyn/io/bicycle_parameters.hpp"

#include "bikedyn/io/parameters.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace bikedyn {

namespace {

struct Field {
  const char* name;
  double BicycleParameters::*member;
};

const std::array<Field, 26>& fields() {
  static const std::array<Field, 26> f{{
      {"w", &BicycleParameters::w},       {"c", &BicycleParameters::c},
      {"lambda", &BicycleParameters::lambda}, {"g", &BicycleParameters::g},
      {"rR", &BicycleParameters::rR},     {"mR", &BicycleParameters::mR},
      {"IRxx", &BicycleParameters::IRxx}, {"IRyy", &BicycleParameters::IRyy},
      {"xB", &BicycleParameters::xB},     {"zB", &BicycleParameters::zB},
      {"mB", &BicycleParameters::mB},     {"IBxx", &BicycleParameters::IBxx},
      {"IByy", &BicycleParameters::IByy}, {"IBzz", &BicycleParameters::IBzz},
      {"IBxz", &BicycleParameters::IBxz}, {"xH", &BicycleParameters::xH},
      {"zH", &BicycleParameters::zH},     {"mH", &BicycleParameters::mH},
      {"IHxx", &BicycleParameters::IHxx}, {"IHyy", &BicycleParameters::IHyy},
      {"IHzz", &BicycleParameters::IHzz}, {"IHxz", &BicycleParameters::IHxz},
      {"rF", &BicycleParameters::rF},     {"mF", &BicycleParameters::mF},
      {"IFxx", &BicycleParameters::IFxx}, {"IFyy", &BicycleParameters::IFyy},
  }};
  return f;
}

const Field& field(const std::string& name) {
  for (const auto& f : fields())
    if (name == f.name) return f;
  throw std::invalid_argument("no bicycle parameter named '" + name + "'");
}

// Principal moments of a tensor [[xx,0,xz],[0,yy,0],[xz,0,zz]].
void check_tensor(const std::string& src, const std::string& body, double xx, double yy, double zz,
                  double xz, const std::string& fields) {
  if (!(xx > 0) || !(yy > 0) || !(zz > 0) || !(xx * zz - xz * xz > 0))
    throw std::invalid_argument(fmt::format(
        "{}: inertia of {} ({}) is not positive definite: need {}xx, {}yy, {}zz > 0 and "
        "{}xx*{}zz > {}xz^2 (got xx={}, yy={}, zz={}, xz={})",
        src, body, fields, body, body, body, body, body, body, xx, yy, zz, xz));
  const double mean = 0.5 * (xx + zz), half = std::sqrt(0.25 * (xx - zz) * (xx - zz) + xz * xz);
  const double p[3] = {mean + half, mean - half, yy};
  const double tol = 1e-12 * (p[0] + p[1] + p[2]);
  for (int i = 0; i < 3; ++i)
    if (p[i] > p[(i + 1) % 3] + p[(i + 2) % 3] + tol)
      throw std::invalid_argument(fmt::format(
          "{}: inertia of {} ({}) violates the triangle inequality: principal moment {:.6g} "
          "exceeds the sum {:.6g} of the other two, which no rigid body can have",
          src, body, fields, p[i], p[(i + 1) % 3] + p[(i + 2) % 3]));
}

}  // namespace

const std::array<const char*, 26>& BicycleParameters::names() {
  static const std::array<const char*, 26> n = [] {
    std::array<const char*, 26> a{};
    for (std::size_t i = 0; i < 26; ++i) a[i] = fields()[i].name;
    return a;
  }();
  return n;
}

double& BicycleParameters::operator[](const std::string& name) { return this->*field(name).member; }
double BicycleParameters::operator[](const std::string& name) const { return this->*field(name).member; }

BicycleParameters BicycleParameters::benchmark() {
  BicycleParameters p;
  p.w = 1.02; p.c = 0.08; p.lambda = M_PI / 10.0; p.g = 9.81;
  p.rR = 0.3; p.mR = 2.0; p.IRxx = 0.0603; p.IRyy = 0.12;
  p.xB = 0.3; p.zB = -0.9; p.mB = 85.0; p.IBxx = 9.2; p.IByy = 11.0; p.IBzz = 2.8; p.IBxz = 2.4;
  p.xH = 0.9; p.zH = -0.7; p.mH = 4.0; p.IHxx = 0.05892; p.IHyy = 0.06; p.IHzz = 0.00708; p.IHxz = -0.00756;
  p.rF = 0.35; p.mF = 3.0; p.IFxx = 0.1405; p.IFyy = 0.28;
  return p;
}

void validate(const BicycleParameters& p, const std::string& src) {
  for (const auto& f : fields())
    if (!std::isfinite(p.*f.member))
      throw std::invalid_argument(src + ": field '" + f.name + "' is not a finite number");
  auto positive = [&](const char* name, double v, const char* what) {
    if (!(v > 0))
      throw std::invalid_argument(fmt::format("{}: field '{}' = {} must be positive ({})", src, name, v, what));
  };
  positive("w", p.w, "wheelbase [m]");
  positive("g", p.g, "gravitational acceleration [m/s^2]");
  positive("rR", p.rR, "rear wheel radius [m]");
  positive("rF", p.rF, "front wheel radius [m]");
  positive("mR", p.mR, "rear wheel mass [kg]");
  positive("mB", p.mB, "rear frame and rider mass [kg]");
  positive("mH", p.mH, "front frame mass [kg]");
  positive("mF", p.mF, "front wheel mass [kg]");
  if (!(std::fabs(p.lambda) < M_PI / 2))
    throw std::invalid_argument(fmt::format(
        "{}: field 'lambda' (lam) = {} rad must lie strictly between -pi/2 and pi/2 (steer-axis tilt from vertical)",
        src, p.lambda));
  // Axisymmetric wheels: Izz = Ixx, so the triangle inequality is Iyy <= 2 Ixx.
  positive("IRxx", p.IRxx, "rear wheel diametral moment of inertia [kg m^2]");
  positive("IRyy", p.IRyy, "rear wheel polar moment of inertia [kg m^2]");
  positive("IFxx", p.IFxx, "front wheel diametral moment of inertia [kg m^2]");
  positive("IFyy", p.IFyy, "front wheel polar moment of inertia [kg m^2]");
  if (p.IRyy > 2 * p.IRxx)
    throw std::invalid_argument(fmt::format(
        "{}: rear wheel inertia violates the triangle inequality: IRyy = {} exceeds 2 IRxx = {}", src, p.IRyy, 2 * p.IRxx));
  if (p.IFyy > 2 * p.IFxx)
    throw std::invalid_argument(fmt::format(
        "{}: front wheel inertia violates the triangle inequality: IFyy = {} exceeds 2 IFxx = {}", src, p.IFyy, 2 * p.IFxx));
  check_tensor(src, "IB", p.IBxx, p.IByy, p.IBzz, p.IBxz, "fields IBxx, IByy, IBzz, IBxz");
  check_tensor(src, "IH", p.IHxx, p.IHyy, p.IHzz, p.IHxz, "fields IHxx, IHyy, IHzz, IHxz");
}

BicycleParameters read_bicycle_parameters(const std::string& path) {
  const ParameterFile file = read_parameter_file(path);
  BicycleParameters p;
  bool seen[26] = {false};
  for (const auto& [raw, v] : file.values) {
    const std::string name = raw == "lam" ? "lambda" : raw;
    int idx = -1;
    for (int i = 0; i < 26; ++i)
      if (name == fields()[i].name) idx = i;
    if (idx < 0) {
      std::string all;
      for (const auto& f : fields()) all += (all.empty() ? "" : ", ") + std::string(f.name == std::string("lambda") ? "lam" : f.name);
      throw std::invalid_argument(fmt::format("{}:{}: unknown field '{}'; a BicycleParameters file has: {}",
                                              path, v.line, raw, all));
    }
    if (seen[idx])
      throw std::invalid_argument(fmt::format("{}:{}: field '{}' given twice (lam and lambda are one field)", path, v.line, raw));
    seen[idx] = true;
    p.*fields()[idx].member = v.value;
  }
  for (int i = 0; i < 26; ++i)
    if (!seen[i])
      throw std::invalid_argument(fmt::format("{}: missing field '{}'{}", path,
                                              fields()[i].name == std::string("lambda") ? "lam" : fields()[i].name,
                                              " (all 26 fields, the 25 benchmark parameters and g, are required)"));
  validate(p, path);
  return p;
}

}  // namespace bikedyn
