// Name lookups in a generated model's tables, with errors that say what was expected.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace bikedyn {

// Index of `name` in a NULL-terminated table; throws naming the table and its entries.
inline int table_index(const char* const* table, const std::string& name, const std::string& what,
                       const std::string& model) {
  std::string all;
  for (int i = 0; table[i]; ++i) {
    if (name == table[i]) return i;
    all += (i ? ", " : "") + std::string(table[i]);
  }
  throw std::invalid_argument("model " + model + " has no " + what + " named '" + name +
                              "'; expected one of: " + all);
}

inline std::vector<std::string> table_names(const char* const* table) {
  std::vector<std::string> v;
  for (int i = 0; table[i]; ++i) v.emplace_back(table[i]);
  return v;
}

template <class Model>
struct ModelInfo {
  static int q(const std::string& n) { return table_index(Model::q_names(), n, "coordinate", Model::kName); }
  static int u(const std::string& n) { return table_index(Model::u_names(), n, "speed", Model::kName); }
  static int z(const std::string& n) { return table_index(Model::z_names(), n, "state", Model::kName); }
  static int input(const std::string& n) { return table_index(Model::inputs_names(), n, "input", Model::kName); }
  static int p(const std::string& n) { return table_index(Model::p_names(), n, "parameter", Model::kName); }
  static int output(const std::string& n) { return table_index(Model::outputs_names(), n, "output", Model::kName); }
  // Whether the model has a parameter of this name (models of one vehicle differ in their tyre's).
  static bool has_p(const std::string& n) {
    for (int i = 0; Model::p_names()[i]; ++i)
      if (n == Model::p_names()[i]) return true;
    return false;
  }
  static bool has_input(const std::string& n) {
    for (int i = 0; i < Model::kNinputs; ++i)
      if (n == Model::inputs_names()[i]) return true;
    return false;
  }
  // Index of a variable in the full state x = [q, u, z].
  static int state(const std::string& n) {
    for (int i = 0; i < Model::kNq; ++i) if (n == Model::q_names()[i]) return i;
    for (int i = 0; i < Model::kNu; ++i) if (n == Model::u_names()[i]) return Model::kNq + i;
    for (int i = 0; i < Model::kNz; ++i) if (n == Model::z_names()[i]) return Model::kNq + Model::kNu + i;
    throw std::invalid_argument("model " + std::string(Model::kName) + " has no state named '" + n + "'");
  }
  // Name of entry i of the full state x = [q, u, z] (no allocation).
  static const char* state_name(int i) {
    if (i < Model::kNq) return Model::q_names()[i];
    if (i < Model::kNq + Model::kNu) return Model::u_names()[i - Model::kNq];
    return Model::z_names()[i - Model::kNq - Model::kNu];
  }
  static std::vector<std::string> state_names() {
    std::vector<std::string> v;
    for (int i = 0; i < Model::kNq; ++i) v.emplace_back(Model::q_names()[i]);
    for (int i = 0; i < Model::kNu; ++i) v.emplace_back(Model::u_names()[i]);
    for (int i = 0; i < Model::kNz; ++i) v.emplace_back(Model::z_names()[i]);
    return v;
  }
};

}  // namespace bikedyn
