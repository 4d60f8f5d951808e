#include "bikedyn/io/parameters.hpp"

#include <cmath>
#include <fstream>
#include <stdexcept>

namespace bikedyn {

namespace {
std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

double parse_number(const std::string& text, const std::string& where) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || trim(text.substr(used)) != "")
    throw std::invalid_argument(where + ": '" + text + "' is not a number");
  if (!std::isfinite(v)) throw std::invalid_argument(where + ": value is not finite");
  return v;
}
}  // namespace

double ParameterFile::get(const std::string& name) const {
  auto it = values.find(name);
  if (it == values.end()) throw std::invalid_argument(path + ": missing field '" + name + "'");
  return it->second.value;
}

ParameterFile read_parameter_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read parameter file " + path);
  ParameterFile f;
  f.path = path;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    const auto hash = line.find('#');
    if (hash != std::string::npos) line = line.substr(0, hash);
    line = trim(line);
    if (line.empty()) continue;
    const std::string where = path + ":" + std::to_string(n);
    const auto eq = line.find('=');
    if (eq == std::string::npos) throw std::invalid_argument(where + ": expected 'name = value'");
    const std::string name = trim(line.substr(0, eq));
    std::string rhs = trim(line.substr(eq + 1));
    if (name.empty()) throw std::invalid_argument(where + ": field name missing");
    ParameterValue v;
    v.line = n;
    const auto pm = rhs.find("+/-");
    if (pm != std::string::npos) {
      v.uncertainty = parse_number(trim(rhs.substr(pm + 3)), where + " (" + name + " uncertainty)");
      rhs = trim(rhs.substr(0, pm));
    }
    v.value = parse_number(rhs, where + " (" + name + ")");
    if (f.values.count(name))
      throw std::invalid_argument(where + ": field '" + name + "' given twice (first on line " +
                                  std::to_string(f.values[name].line) + ")");
    f.values[name] = v;
  }
  return f;
}

void apply_parameters(const ParameterFile& file, const char* const* names, double* p,
                      const std::map<std::string, std::string>& aliases,
                      const std::vector<std::string>& ignore) {
  for (const auto& [raw, v] : file.values) {
    auto a = aliases.find(raw);
    const std::string name = a == aliases.end() ? raw : a->second;
    bool ignored = false;
    for (const auto& i : ignore) ignored |= i == raw;
    if (ignored) continue;
    int idx = -1;
    std::string all;
    for (int i = 0; names[i]; ++i) {
      if (name == names[i]) idx = i;
      all += (i ? ", " : "") + std::string(names[i]);
    }
    if (idx < 0)
      throw std::invalid_argument(file.path + ":" + std::to_string(v.line) + ": unknown field '" + raw +
                                  "'; expected one of: " + all);
    p[idx] = v.value;
  }
}

}  // namespace bikedyn
