#include "bikedyn/io/tyre_data.hpp"

#include "bikedyn/io/parameters.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace bikedyn {

BicycleTyres default_tyres() { return BicycleTyres{}; }

StaticLoads static_loads(const BicycleParameters& p) {
  // Moments about the rear contact point; the wheel centres are above their contacts.
  const double m = p.mR + p.mB + p.mH + p.mF;
  StaticLoads s;
  s.front = p.g * (p.mB * p.xB + p.mH * p.xH + p.mF * p.w) / p.w;
  s.rear = p.g * m - s.front;
  return s;
}

BicycleTyres read_tyre_file(const std::string& path) {
  const ParameterFile f = read_parameter_file(path);
  BicycleTyres t = default_tyres();
  t.source = path;
  struct Field {
    const char* name;
    double TyreData::*member;
    bool positive;
  };
  const Field fields[] = {
      {"kz", &TyreData::kz, true},          {"cz", &TyreData::cz, false},
      {"Ca_per_load", &TyreData::Ca_per_load, true}, {"Ck_per_load", &TyreData::Ck_per_load, true},
      {"Cg_per_load", &TyreData::Cg_per_load, false}, {"sigma_alpha", &TyreData::sigma_alpha, true},
      {"sigma_kappa", &TyreData::sigma_kappa, true},
  };
  for (const auto& [raw, v] : f.values) {
    std::string name = raw;
    int which = 0;  // 0 both, 1 rear, 2 front
    bool found = false;
    auto match = [&](const std::string& base) {
      if (name == base) { which = 0; return true; }
      if (name == base + "R") { which = 1; return true; }
      if (name == base + "F") { which = 2; return true; }
      return false;
    };
    const std::string where = fmt::format("{}:{}", path, v.line);
    if (match("load_dependent")) {
      if (v.value != 0.0 && v.value != 1.0)
        throw std::invalid_argument(where + ": field '" + raw + "' must be 0 or 1");
      if (which != 2) t.rear.load_dependent = v.value == 1.0;
      if (which != 1) t.front.load_dependent = v.value == 1.0;
      continue;
    }
    for (const auto& fd : fields) {
      if (!match(fd.name)) continue;
      found = true;
      if (fd.positive ? !(v.value > 0) : !(v.value >= 0))
        throw std::invalid_argument(fmt::format("{}: field '{}' = {} must be {}", where, raw, v.value,
                                                fd.positive ? "positive" : "non-negative"));
      if (which != 2) t.rear.*fd.member = v.value;
      if (which != 1) t.front.*fd.member = v.value;
      break;
    }
    if (!found) {
      std::string all;
      for (const auto& fd : fields) all += std::string(all.empty() ? "" : ", ") + fd.name;
      throw std::invalid_argument(where + ": unknown field '" + raw + "'; expected one of " + all +
                                  ", load_dependent (each optionally with suffix R or F)");
    }
  }
  return t;
}

}  // namespace bikedyn
