// A generated model's kernels as callables on a KernelPoint, every one its view declares
// (the generated model_list.hpp), and the pairs (Jacobian kernel, kernel it differentiates)
// found from the kernels' names, with row and column names from the model's tables.
#pragma once

#include "finite_differences.hpp"
#include "kernel_call.hpp"
#include "model_list.hpp"

#include <cstddef>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace bikedyn::test {

// Names of a NULL-terminated generated table that must have exactly n entries.
inline std::vector<std::string> table(const char* const* t, int n, const std::string& what) {
  std::vector<std::string> v;
  for (int i = 0; t[i]; ++i) v.emplace_back(t[i]);
  if (static_cast<int>(v.size()) != n)
    throw std::logic_error(what + " table has " + std::to_string(v.size()) + " entries, the header says " +
                           std::to_string(n));
  return v;
}

template <class Model>
std::vector<std::string> names_of(Block b) {
  switch (b) {
    case Block::kQ: return table(Model::q_names(), Model::kNq, "q");
    case Block::kU: return table(Model::u_names(), Model::kNu, "u");
    case Block::kZ: return table(Model::z_names(), Model::kNz, "z");
    case Block::kInputs: return table(Model::inputs_names(), Model::kNinputs, "inputs");
  }
  return {};
}

template <class Model>
std::vector<Column> columns_of(std::initializer_list<Block> blocks) {
  std::vector<Column> c;
  for (Block b : blocks) {
    const auto n = names_of<Model>(b);
    for (std::size_t i = 0; i < n.size(); ++i) c.push_back({b, static_cast<int>(i), n[i]});
  }
  return c;
}

// A point from a full state x = [q, u, z], parameters p and multiplier a.
template <class Model>
KernelPoint point_from_state(const double* x, const std::vector<double>& p, const std::vector<double>& a = {},
                             const std::vector<double>& inputs = {}) {
  KernelPoint k;
  k.q.assign(x, x + Model::kNq);
  k.u.assign(x + Model::kNq, x + Model::kNq + Model::kNu);
  k.z.assign(x + Model::kNq + Model::kNu, x + Model::kNq + Model::kNu + Model::kNz);
  k.inputs = inputs.empty() ? std::vector<double>(Model::kNinputs, 0.0) : inputs;
  k.p = p;
  k.a = a.empty() ? std::vector<double>(Model::kNu, 0.0) : a;
  return k;
}

// The constraint sizes of a constrained model's view (zero for the others).
template <class Model, class = void>
struct ConstraintSizes {
  static constexpr int kDependentSpeeds = 0, kHolonomic = 0;
};
template <class Model>
struct ConstraintSizes<Model, std::void_t<decltype(Model::kNuDependent), decltype(Model::kNholonomic)>> {
  static constexpr int kDependentSpeeds = Model::kNuDependent, kHolonomic = Model::kNholonomic;
};

// The size of each output array of a kernel, by the kernel's name: the standard kernels
// (generator/core/model.cpp) and the models' extra kernels (their model files; the sizes are
// in the comments of generated/<model>/<model>.h). Empty for a kernel the tests do not know.
template <class Model>
std::vector<std::size_t> kernel_array_sizes(const std::string& name) {
  constexpr std::size_t nq = Model::kNq, nu = Model::kNu, nz = Model::kNz, nin = Model::kNinputs,
                        n = nq + nu + nz;
  constexpr std::size_t nd = ConstraintSizes<Model>::kDependentSpeeds, nh = ConstraintSizes<Model>::kHolonomic;
  if (name == "mass_matrix") return {nu * nu};
  if (name == "forcing") return {nu};
  if (name == "dynamics") return {nu * nu, nu};
  if (name == "kinematics") return {nq};
  if (name == "kinematics_jac_q") return {nq * nq};
  if (name == "kinematics_jac_u") return {nq * nu};
  if (name == "relaxation") return {nz};
  if (name == "relaxation_jac_q_u_z") return {nz * n};
  if (name == "relaxation_jac_inputs") return {nz * nin};
  if (name == "forcing_jac_q_u_z") return {nu * n};
  if (name == "forcing_jac_inputs") return {nu * nin};
  if (name == "mass_matrix_times_jac_q") return {nu * nq};
  if (name == "outputs") return {static_cast<std::size_t>(Model::kNoutputs)};
  // The integrator's fused kernels.
  if (name == "step_terms") return {nu * nu, nu, nq, nz};
  if (name == "step_jacobians") return {nq * nq, nq * nu, nu * n, nz * n, nu * nq};
  // The no-slip bicycle's constraints (generator/models/whipple.cpp).
  if (name == "velocity_constraint") return {nd * nu};
  if (name == "velocity_constraint_bias") return {nd};
  if (name == "constrained_dynamics") return {nu * nu, nu, nd};
  if (name == "holonomic") return {nh};
  if (name == "holonomic_jac_q") return {nh * nq};
  // M, C1, K0, K2 of Meijaard et al. (2007) eq. (2.1), 2 x 2 each.
  if (name == "benchmark_matrices") return {4, 4, 4, 4};
  // The rider's head: acceleration, specific force, angular velocity and acceleration, 3 each
  // (generator/models/bicycle.cpp).
  if (name == "head_motion") return {12};
  // The motorcycle's cueing signals: specific force, angular velocity and acceleration in
  // rear-frame axes, head position and velocity in road axes, 3 each.
  if (name == "head_cues") return {15};
  return {};
}

struct NamedKernel {
  std::string name;                  // without the model prefix
  std::size_t size;                  // numbers written: all output arrays, one after the other
  PointFunction call;
  std::vector<std::size_t> arrays;   // the size of each output array
  bool takes_a = false;
};

// Every kernel of a model, from its view's declarations (GeneratedKernels, generated). Throws
// std::logic_error naming a kernel whose output sizes the tests do not know, so that a new
// kernel fails every suite until kernel_array_sizes describes it.
template <class Model>
const std::vector<NamedKernel>& all_kernels() {
  static const std::vector<NamedKernel> k = [] {
    std::vector<NamedKernel> out;
    for (const GeneratedKernel& g : GeneratedKernels<Model>::list()) {
      const std::vector<std::size_t> arrays = kernel_array_sizes<Model>(g.name);
      if (arrays.size() != static_cast<std::size_t>(g.arrays))
        throw std::logic_error(std::string(Model::kName) + "_" + g.name + " writes " + std::to_string(g.arrays) +
                               " arrays; tests/support/model_kernels.hpp (kernel_array_sizes) knows " +
                               std::to_string(arrays.size()));
      std::size_t size = 0;
      for (std::size_t a : arrays) size += a;
      const auto call = g.call;
      out.push_back({g.name, size,
                     [call, arrays](const KernelPoint& x, double* o) {
                       double* ptr[8];
                       for (std::size_t i = 0; i < arrays.size() && i < 8; ++i) {
                         ptr[i] = o;
                         o += arrays[i];
                       }
                       return call(x, ptr);
                     },
                     arrays, g.takes_a});
      if (arrays.size() > 8) throw std::logic_error(g.name + ": more than 8 output arrays");
    }
    if (out.empty()) throw std::logic_error(std::string(Model::kName) + ": the generated list has no kernel");
    return out;
  }();
  return k;
}

template <class Model>
bool has_kernel(const std::string& name) {
  for (const auto& k : all_kernels<Model>())
    if (k.name == name) return true;
  return false;
}

template <class Model>
const NamedKernel& kernel_named(const std::string& name) {
  for (const auto& k : all_kernels<Model>())
    if (k.name == name) return k;
  throw std::logic_error(std::string("the model ") + Model::kName + " has no kernel " + name);
}

// Names of the rows of the kernel `of` (what a Jacobian of it differentiates).
template <class Model>
std::vector<std::string> row_names_of(const std::string& of, std::size_t rows) {
  if (of == "forcing" || of == "mass_matrix_times") return names_of<Model>(Block::kU);
  if (of == "kinematics") return names_of<Model>(Block::kQ);
  if (of == "relaxation") return names_of<Model>(Block::kZ);
  std::vector<std::string> v;
  for (std::size_t i = 0; i < rows; ++i) v.push_back(of + "[" + std::to_string(i) + "]");
  return v;
}

// Every Jacobian kernel of a model with the kernel it differentiates, from the naming rule
// (CONVENTIONS.md): `<of>_jac_<variables>` differentiates the kernel <of> with respect to the
// variables listed after jac_, in column order (q, u, z, inputs). `mass_matrix_times_jac_q`
// differentiates M(q) a, with M from the mass_matrix kernel. Throws std::logic_error naming a
// Jacobian kernel that cannot be paired, so that none goes unchecked.
template <class Model>
std::vector<JacobianSpec> jacobian_specs() {
  const std::string pre = std::string(Model::kName) + "_";
  std::vector<JacobianSpec> s;
  for (const NamedKernel& k : all_kernels<Model>()) {
    const std::size_t at = k.name.find("_jac_");
    if (at == std::string::npos) continue;
    const std::string of = k.name.substr(0, at), vars = k.name.substr(at + 5);
    std::vector<Block> blocks;
    for (std::size_t b = 0; b <= vars.size();) {
      const std::size_t e = std::min(vars.find('_', b), vars.size());
      const std::string v = vars.substr(b, e - b);
      if (v == "q") blocks.push_back(Block::kQ);
      else if (v == "u") blocks.push_back(Block::kU);
      else if (v == "z") blocks.push_back(Block::kZ);
      else if (v == "inputs") blocks.push_back(Block::kInputs);
      else throw std::logic_error(pre + k.name + ": '" + v + "' after jac_ is not q, u, z or inputs");
      b = e + 1;
    }
    std::vector<Column> columns;
    for (Block b : blocks) {
      const auto n = names_of<Model>(b);
      for (std::size_t i = 0; i < n.size(); ++i) columns.push_back({b, static_cast<int>(i), n[i]});
    }
    PointFunction value;
    std::size_t rows = 0;
    if (of == "mass_matrix_times") {
      // d(M(q) a)/dq against differences of M(q) a, with M from the mass_matrix kernel.
      const PointFunction mass = kernel_named<Model>("mass_matrix").call;
      rows = Model::kNu;
      value = [mass](const KernelPoint& x, double* o) {
        double M[Model::kNu * Model::kNu + 1];
        const int st = mass(x, M);
        for (int i = 0; i < Model::kNu; ++i) {
          o[i] = 0.0;
          for (int j = 0; j < Model::kNu; ++j) o[i] += M[i + j * Model::kNu] * x.a[j];
        }
        return st;
      };
    } else {
      if (!has_kernel<Model>(of)) throw std::logic_error(pre + k.name + " differentiates " + pre + of + ", which the model lacks");
      const NamedKernel& f = kernel_named<Model>(of);
      if (f.arrays.size() != 1) throw std::logic_error(pre + k.name + " differentiates " + pre + of + ", which writes several arrays");
      rows = f.size;
      value = f.call;
    }
    if (rows * columns.size() != k.size)
      throw std::logic_error(pre + k.name + " writes " + std::to_string(k.size) + " entries, not " +
                             std::to_string(rows) + " rows x " + std::to_string(columns.size()) + " columns");
    s.push_back({pre + k.name, pre + of, row_names_of<Model>(of, rows), columns, value, k.call});
  }
  return s;
}

}  // namespace bikedyn::test
