// Parameter files: `name = value` per line, optionally `value+/-uncertainty` (the
// BicycleParameters text format), `#` comments. Errors name the file, line and field.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace bikedyn {

struct ParameterValue {
  double value = 0.0;
  double uncertainty = 0.0;
  int line = 0;
};

struct ParameterFile {
  std::string path;
  std::map<std::string, ParameterValue> values;
  // The value of a field, or an error naming the file and the field.
  double get(const std::string& name) const;
  bool has(const std::string& name) const { return values.count(name) != 0; }
};

ParameterFile read_parameter_file(const std::string& path);

// Applies `file` to a model's parameter vector by name. Fields in `aliases` are renamed
// first (e.g. lam -> lambda). Unknown fields are errors unless listed in `ignore`.
void apply_parameters(const ParameterFile& file, const char* const* names, double* p,
                      const std::map<std::string, std::string>& aliases = {},
                      const std::vector<std::string>& ignore = {});

}  // namespace bikedyn
