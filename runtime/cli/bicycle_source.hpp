// The bicycle-family commands' source of parameters (simulate/eig/turn/steady/identify of the
// tyred bicycle and the motorcycle): a BicycleParameters file or the benchmark, a tyre file or
// the defaults, a --machine file of the model's own parameters and --param overrides, converted
// to a model's parameter vector in one place and checked there.
#pragma once

#include "common.hpp"
#include "validation.hpp"
#include "bikedyn/vehicles/bicycle/bicycle.hpp"
#include "bikedyn/vehicles/bicycle/bicycle_scenarios.hpp"

#include "bicycle_relax.hpp"
#include "motorcycle.hpp"
#include "motorcycle_rider.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <iostream>
#include <string>
#include <type_traits>
#include <vector>

namespace bikedyn::cli {

// The models built on the motorcycle (toroidal tyres, trail, damper, air): the motorcycle and
// the motorcycle with a leaning rider.
template <class Model>
inline constexpr bool kIsMotorcycle =
    std::is_same_v<Model, models::Motorcycle> || std::is_same_v<Model, models::MotorcycleRider>;

// The rider's upper body of motorcycle_rider: a mass inside the rear frame's, a stiffness and a
// damping that are not negative, and what remains of the rear frame when the upper body is
// taken out of it (the model's own parallel-axis split, generator/models/bicycle.cpp) a rigid
// body: positive mass, a positive definite inertia obeying the triangle inequality. So is the
// upper body's own inertia.
template <class Model>
void check_rider_split(const double* p, const ParameterOrigins& origin) {
  auto at = [&](const char* n) { return p[ModelInfo<Model>::p(n)]; };
  auto from = [&](const char* n) { return origin[ModelInfo<Model>::p(n)]; };
  // Where a group of parameters came from: each different origin once.
  auto from_all = [&](std::initializer_list<const char*> names) {
    std::vector<std::string> seen;
    for (const char* n : names)
      if (std::find(seen.begin(), seen.end(), from(n)) == seen.end()) seen.push_back(from(n));
    std::string out;
    for (std::size_t i = 0; i < seen.size(); ++i) out += (i ? ", " : "") + seen[i];
    return out;
  };
  const double mB = at("mB"), mU = at("mU");
  if (!(mU > 0 && mU < mB))
    throw std::invalid_argument(fmt::format(
        "parameter mU = {} kg (from {}) must lie in (0, mB) = (0, {} kg): the rider's upper body is a part of the rear "
        "frame with rider (mB, from {})",
        mU, from("mU"), mB, from("mB")));
  require_in<Model>(p, origin, "k_lean", {0.0, 1e7, "N*m/rad"});
  require_in<Model>(p, origin, "c_lean", {0.0, 1e5, "N*m*s/rad"});
  for (const char* n : {"xU", "zU", "xL", "zL"}) require_in<Model>(p, origin, n, {-10.0, 10.0, "m"});
  // Principal moments of [[xx, 0, xz], [0, yy, 0], [xz, 0, zz]]: yy and mean +- half.
  auto check_body = [&](const std::string& body, const std::string& fields, double xx, double yy, double zz,
                        double xz) {
    const double mean = 0.5 * (xx + zz), half = std::sqrt(0.25 * (xx - zz) * (xx - zz) + xz * xz);
    const double a = mean - half, b = yy, c = mean + half;
    const double tol = 1e-12 * (std::fabs(a) + std::fabs(b) + std::fabs(c));
    const std::string what =
        fmt::format("the {} ({}) has inertia xx = {:.6g}, yy = {:.6g}, zz = {:.6g}, xz = {:.6g} kg m^2 (benchmark "
                    "axes), principal moments {:.6g}, {:.6g}, {:.6g} kg m^2",
                    body, fields, xx, yy, zz, xz, a, b, c);
    if (!(a > 0 && b > 0 && std::isfinite(c)))
      throw std::invalid_argument(what + ": not positive definite; expected upper-body parameters that leave a rigid "
                                         "body (positive principal moments)");
    const double largest = std::max(b, c);
    const double others = a + b + c - largest;
    if (largest > others + tol)
      throw std::invalid_argument(what + fmt::format(": it violates the triangle inequality (the largest, {:.6g}, "
                                                     "exceeds the sum of the other two, {:.6g}); expected upper-body "
                                                     "parameters that leave a rigid body",
                                                     largest, others));
  };
  check_body("rider's upper body", fmt::format("IUxx, IUyy, IUzz, IUxz from {}", from_all({"IUxx", "IUyy", "IUzz", "IUxz"})),
             at("IUxx"), at("IUyy"),
             at("IUzz"), at("IUxz"));
  // The remaining rear frame, as the model computes it: with d the offset of a centre of mass
  // from the whole rear frame's, a mass m holds m (dz^2, dx^2 + dz^2, dx^2) of (xx, yy, zz)
  // and -m dx dz of the xz product.
  const double mr = mB - mU;
  const double xB = at("xB"), zB = at("zB"), xU = at("xU"), zU = at("zU");
  const double xr = (mB * xB - mU * xU) / mr, zr = (mB * zB - mU * zU) / mr;
  const double dUx = xU - xB, dUz = zU - zB, drx = xr - xB, drz = zr - zB;
  const double xx = at("IBxx") - at("IUxx") - mU * dUz * dUz - mr * drz * drz;
  const double yy = at("IByy") - at("IUyy") - mU * (dUx * dUx + dUz * dUz) - mr * (drx * drx + drz * drz);
  const double zz = at("IBzz") - at("IUzz") - mU * dUx * dUx - mr * drx * drx;
  const double xz = at("IBxz") - at("IUxz") + mU * dUx * dUz + mr * drx * drz;
  check_body("rear frame without the rider's upper body",
             fmt::format("mB - mU = {:.6g} kg at x = {:.6g}, z = {:.6g} m: the rear frame with rider mB, xB, zB, IB.. "
                         "from {} less the upper body mU, xU, zU, IU.. from {}",
                         mr, xr, zr, from_all({"mB", "xB", "zB", "IBxx", "IByy", "IBzz", "IBxz"}),
                         from_all({"mU", "xU", "zU", "IUxx", "IUyy", "IUzz", "IUxz"})),
             xx, yy, zz, xz);
}

struct BicycleSource {
  std::string bicycle_file, tyre_file, machine_file;
  bool strict_inertia = false;
  double stiffness = 1.0;
  std::vector<std::string> params;

  BicycleParameters bicycle() const {
    const BicycleParameters b =
        bicycle_file.empty() ? BicycleParameters::benchmark() : read_bicycle_parameters(bicycle_file, {strict_inertia});
    return b;
  }
  std::string bicycle_name() const { return bicycle_file.empty() ? "benchmark bicycle" : bicycle_file; }
  BicycleTyres tyres() const {
    BicycleTyres t = tyre_file.empty() ? default_tyres() : read_tyre_file(tyre_file);
    if (stiffness != 1.0) t = stiffened(t, stiffness);
    return t;
  }
  // The model's parameters, converted in this one place: the bicycle (file or benchmark) and
  // the tyres at its static loads, then the --machine file of the model's own parameters by
  // name (a motorcycle's crown radii, trails, damper, air), then the --param overrides; checked.
  template <class Model = models::BicycleRelax>
  typename OdeSystem<Model>::Params parameters() const {
    typename OdeSystem<Model>::Params p = bicycle_model_parameters<Model>(bicycle(), tyres());
    ParameterOrigins origin = apply_overrides<Model>(machine_file, params, p.data());
    // Name where each value came from: the bicycle (file or benchmark), the tyres (file or
    // defaults, scaled by --stiffness), or the model's own defaults (saddle and head points).
    const std::string tyre_origin = (tyre_file.empty() ? std::string("the default tyres") : tyre_file) +
                                    (stiffness != 1.0 ? fmt::format(" scaled by --stiffness {}", stiffness) : "");
    for (int i = 0; i < Model::kNp; ++i) {
      if (origin[i] != "default") continue;
      const std::string name = Model::p_names()[i];
      bool bicycle_field = false, tyre_field = false;
      for (const char* n : BicycleParameters::names()) bicycle_field |= name == n;
      for (const char* n : {"kz", "cz", "Ca", "Can", "Ck", "Ckn", "Cg", "sa", "sk"})
        for (const char* s : {"R", "F"}) tyre_field |= name == std::string(n) + s;
      origin[i] = bicycle_field ? (bicycle_file.empty() ? std::string("the benchmark bicycle") : bicycle_file)
                  : tyre_field  ? tyre_origin
                                : std::string("the model's defaults");
    }
    // Overrides are checked as a bicycle file is, and the tyres for physical sense.
    BicycleParameters b;
    for (const char* n : BicycleParameters::names()) b[n] = p[ModelInfo<Model>::p(n)];
    b.source = params.empty() ? bicycle_name() : bicycle_name() + " with --param overrides";
    require_wheels_for_tyres(b);
    validate(b, b.source, {strict_inertia});
    // Warnings once, for the bicycle the model runs (the file with the overrides applied).
    for (const auto& w : bicycle_warnings(b)) std::cerr << "warning: " << w << "\n";
    const StaticLoads loads = static_loads(b);
    for (const char* s : {"R", "F"}) {
      const std::string S = s;
      // Vertical stiffness: the static deflection under the wheel's load below a quarter of
      // its radius (a softer tyre puts the wheel centre far below the road), and no stiffer
      // than 1e12 N/m, where the steady state stops being resolvable in double precision.
      require_in<Model>(p.data(), origin, "kz" + S, {1.0, 1e12, "N/m"});
      const int ikz = ModelInfo<Model>::p("kz" + S), ir = ModelInfo<Model>::p("r" + S);
      const double load = S == "R" ? loads.rear : loads.front;
      if (!(load / p[ikz] < 0.25 * p[ir]))
        throw std::invalid_argument(fmt::format(
            "parameter kz{} = {} N/m (from {}) is too soft: the static load {:.1f} N would compress the tyre by "
            "{:.3g} m, more than a quarter of the wheel radius {} m; expected kz{} > {:.3g} N/m",
            S, p[ikz], origin[ikz], load, load / p[ikz], p[ir], S, 4.0 * load / p[ir]));
      for (const char* n : {"sa", "sk"}) require_in<Model>(p.data(), origin, n + S, {1e-4, 10.0, "m"});
      require_in<Model>(p.data(), origin, "cz" + S, {0.0, 1e8, "N*s/m"});
      for (const char* n : {"Ck", "Ca", "Cg"}) require_in<Model>(p.data(), origin, n + S, {0.0, 1e9, "N or N/rad"});
      for (const char* n : {"Ckn", "Can"}) require_in<Model>(p.data(), origin, n + S, {0.0, 1e4, "per unit load"});
      const int ica = ModelInfo<Model>::p("Ca" + S), ican = ModelInfo<Model>::p("Can" + S);
      if (p[ica] == 0.0 && p[ican] == 0.0)
        throw std::invalid_argument(fmt::format("parameters Ca{} and Can{} (from {}) are both zero: the tyre would have no "
                                                "cornering stiffness; expected a positive Ca{} or Can{}",
                                                S, S, origin[ica], S, S));
      if constexpr (kIsMotorcycle<Model>) {
        // The torus: a crown radius below the wheel radius (its tube centre circle, R - rho,
        // must be a circle); a pneumatic trail of at most half the radius (a contact patch
        // longer than the wheel is no tyre).
        const int irho = ModelInfo<Model>::p("rho" + S);
        if (!(p[irho] >= 0.0 && p[irho] < p[ir]))
          throw std::invalid_argument(fmt::format(
              "parameter rho{} = {} m (from {}) must lie in [0, r{}) = [0, {} m): the crown radius of a toroidal tyre is "
              "below its wheel radius",
              S, p[irho], origin[irho], S, p[ir]));
        require_in<Model>(p.data(), origin, "tp" + S, {0.0, 0.5 * p[ir], "m"});
      }
    }
    if constexpr (kIsMotorcycle<Model>) {
      require_in<Model>(p.data(), origin, "c_steer", {0.0, 1e4, "N*m*s/rad"});
      require_in<Model>(p.data(), origin, "rho_air", {1e-3, 10.0, "kg/m^3"});
      require_in<Model>(p.data(), origin, "CdA", {0.0, 10.0, "m^2"});
      require_in<Model>(p.data(), origin, "ClA", {-10.0, 10.0, "m^2"});
      for (const char* n : {"xA", "zA"}) require_in<Model>(p.data(), origin, n, {-10.0, 10.0, "m"});
    }
    if constexpr (std::is_same_v<Model, models::MotorcycleRider>) check_rider_split<Model>(p.data(), origin);
    return p;
  }
  void add_options(CLI::App* c) {
    add_input_file(c, "--bicycle", bicycle_file, "BicycleParameters file (default: the benchmark bicycle)");
    c->add_flag("--strict-inertia", strict_inertia, "refuse measured inertias outside the triangle inequality");
    add_input_file(c, "--tyres", tyre_file,
                   "tyre data file (default: the values of generated/parameter_tables/bicycle_tyre_default.txt)");
    add_input_file(c, "--machine", machine_file,
                   "the model's own parameters by name, name = value lines (a motorcycle's rhoR, tpR, c_steer, CdA, "
                   "...), applied after --bicycle and --tyres and before --param");
    add_number(c, "--stiffness", stiffness, {1e-3, 1e6, ""},
               "scale tyre stiffnesses by this factor and relaxation lengths by its inverse (towards no slip)")
        ->capture_default_str();
    add_repeatable(c, "-p,--param", params, "override a model parameter: name=value (repeatable)");
  }
};

// An input pulse input:amplitude:start:duration, its input one of the model's.
template <class Model = models::BicycleRelax>
InputPulse parse_pulse(const std::string& s) {
  // input:amplitude:start:duration
  std::vector<std::string> parts;
  std::string cur;
  for (char c : s) {
    if (c == ':') {
      parts.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  parts.push_back(cur);
  if (parts.size() != 4) throw std::invalid_argument("--pulse expects input:amplitude:start:duration, got '" + s + "'");
  InputPulse p;
  p.input = parts[0];
  ModelInfo<Model>::input(p.input);  // validates the name
  p.amplitude = parse_number(parts[1], "--pulse " + s + ": amplitude");
  p.start = parse_number(parts[2], "--pulse " + s + ": start");
  p.duration = parse_number(parts[3], "--pulse " + s + ": duration");
  require_in("--pulse " + s + ": amplitude", p.amplitude, {-1e4, 1e4, "N or N m"});
  require_in("--pulse " + s + ": start", p.start, {0.0, kEndTime.hi, "s"});
  require_in("--pulse " + s + ": duration", p.duration, {0.0, kEndTime.hi, "s", true});
  return p;
}

}  // namespace bikedyn::cli
