// A generated model's kernels as callables on a KernelPoint, and the pairs (Jacobian
// kernel, kernel it differentiates) with row and column names from the model's tables.
#pragma once

#include "finite_differences.hpp"

#include <stdexcept>
#include <string>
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

// Calls `kernel(t, q, u, z, inputs, p, out)` of the model at a point.
#define BIKEDYN_KERNEL(Model, kernel)                                                             \
  [](const ::bikedyn::test::KernelPoint& x, double* o) {                                          \
    return Model::kernel(x.t, x.q.data(), x.u.data(), x.z.data(), x.inputs.data(), x.p.data(), o); \
  }

// Every Jacobian kernel of a model with the kernel it differentiates.
template <class Model>
std::vector<JacobianSpec> jacobian_specs() {
  using B = Block;
  const std::string pre = std::string(Model::kName) + "_";
  const auto q = names_of<Model>(B::kQ), u = names_of<Model>(B::kU), z = names_of<Model>(B::kZ);
  std::vector<JacobianSpec> s;
  s.push_back({pre + "forcing_jac_q_u_z", pre + "forcing", u, columns_of<Model>({B::kQ, B::kU, B::kZ}),
               BIKEDYN_KERNEL(Model, forcing), BIKEDYN_KERNEL(Model, forcing_jac_q_u_z)});
  s.push_back({pre + "forcing_jac_inputs", pre + "forcing", u, columns_of<Model>({B::kInputs}),
               BIKEDYN_KERNEL(Model, forcing), BIKEDYN_KERNEL(Model, forcing_jac_inputs)});
  s.push_back({pre + "kinematics_jac_q", pre + "kinematics", q, columns_of<Model>({B::kQ}),
               BIKEDYN_KERNEL(Model, kinematics), BIKEDYN_KERNEL(Model, kinematics_jac_q)});
  s.push_back({pre + "kinematics_jac_u", pre + "kinematics", q, columns_of<Model>({B::kU}),
               BIKEDYN_KERNEL(Model, kinematics), BIKEDYN_KERNEL(Model, kinematics_jac_u)});
  s.push_back({pre + "relaxation_jac_q_u_z", pre + "relaxation", z, columns_of<Model>({B::kQ, B::kU, B::kZ}),
               BIKEDYN_KERNEL(Model, relaxation), BIKEDYN_KERNEL(Model, relaxation_jac_q_u_z)});
  s.push_back({pre + "relaxation_jac_inputs", pre + "relaxation", z, columns_of<Model>({B::kInputs}),
               BIKEDYN_KERNEL(Model, relaxation), BIKEDYN_KERNEL(Model, relaxation_jac_inputs)});
  // d(M(q) a)/dq against differences of M(q) a, with M from the mass_matrix kernel.
  s.push_back({pre + "mass_matrix_times_jac_q", pre + "mass_matrix (times a)", u, columns_of<Model>({B::kQ}),
               [](const KernelPoint& x, double* o) {
                 double M[Model::kNu * Model::kNu];
                 const int st = Model::mass_matrix(x.t, x.q.data(), x.u.data(), x.z.data(), x.inputs.data(),
                                                   x.p.data(), M);
                 for (int i = 0; i < Model::kNu; ++i) {
                   o[i] = 0.0;
                   for (int j = 0; j < Model::kNu; ++j) o[i] += M[i + j * Model::kNu] * x.a[j];
                 }
                 return st;
               },
               [](const KernelPoint& x, double* o) {
                 return Model::mass_matrix_times_jac_q(x.t, x.q.data(), x.u.data(), x.z.data(), x.inputs.data(),
                                                       x.p.data(), x.a.data(), o);
               }});
  return s;
}

struct NamedKernel {
  std::string name;   // without the model prefix
  std::size_t size;   // numbers written: all output arrays, one after the other
  PointFunction call;
};

// Every standard kernel of a model.
template <class Model>
const std::vector<NamedKernel>& all_kernels() {
  constexpr std::size_t nq = Model::kNq, nu = Model::kNu, nz = Model::kNz, nin = Model::kNinputs;
  static const std::vector<NamedKernel> k{
      {"mass_matrix", nu * nu, BIKEDYN_KERNEL(Model, mass_matrix)},
      {"forcing", nu, BIKEDYN_KERNEL(Model, forcing)},
      {"dynamics", nu * nu + nu,
       [](const KernelPoint& x, double* o) {
         return Model::dynamics(x.t, x.q.data(), x.u.data(), x.z.data(), x.inputs.data(), x.p.data(), o,
                                o + Model::kNu * Model::kNu);
       }},
      {"kinematics", nq, BIKEDYN_KERNEL(Model, kinematics)},
      {"kinematics_jac_q", nq * nq, BIKEDYN_KERNEL(Model, kinematics_jac_q)},
      {"kinematics_jac_u", nq * nu, BIKEDYN_KERNEL(Model, kinematics_jac_u)},
      {"relaxation", nz, BIKEDYN_KERNEL(Model, relaxation)},
      {"relaxation_jac_q_u_z", nz * (nq + nu + nz), BIKEDYN_KERNEL(Model, relaxation_jac_q_u_z)},
      {"relaxation_jac_inputs", nz * nin, BIKEDYN_KERNEL(Model, relaxation_jac_inputs)},
      {"forcing_jac_q_u_z", nu * (nq + nu + nz), BIKEDYN_KERNEL(Model, forcing_jac_q_u_z)},
      {"forcing_jac_inputs", nu * nin, BIKEDYN_KERNEL(Model, forcing_jac_inputs)},
      {"mass_matrix_times_jac_q", nu * nq,
       [](const KernelPoint& x, double* o) {
         return Model::mass_matrix_times_jac_q(x.t, x.q.data(), x.u.data(), x.z.data(), x.inputs.data(),
                                               x.p.data(), x.a.data(), o);
       }},
      {"outputs", static_cast<std::size_t>(Model::kNoutputs), BIKEDYN_KERNEL(Model, outputs)},
      // The fused kernels of the integrator: their arrays one after the other.
      {"step_terms", nu * nu + nu + nq + nz,
       [](const KernelPoint& x, double* o) {
         constexpr std::size_t nu = Model::kNu, nq = Model::kNq;
         return Model::step_terms(x.t, x.q.data(), x.u.data(), x.z.data(), x.inputs.data(), x.p.data(), o,
                                  o + nu * nu, o + nu * nu + nu, o + nu * nu + nu + nq);
       }},
      {"step_jacobians", nq * nq + nq * nu + (nu + nz) * (nq + nu + nz) + nu * nq,
       [](const KernelPoint& x, double* o) {
         constexpr std::size_t nq = Model::kNq, nu = Model::kNu, nz = Model::kNz, n = nq + nu + nz;
         double* kq = o;
         double* ku = kq + nq * nq;
         double* fj = ku + nq * nu;
         double* gj = fj + nu * n;
         double* maq = gj + nz * n;
         return Model::step_jacobians(x.t, x.q.data(), x.u.data(), x.z.data(), x.inputs.data(), x.p.data(),
                                      x.a.data(), kq, ku, fj, gj, maq);
       }},
  };
  return k;
}

template <class Model>
const NamedKernel& kernel_named(const std::string& name) {
  for (const auto& k : all_kernels<Model>())
    if (k.name == name) return k;
  throw std::logic_error("the tests do not know the kernel " + name + " (tests/support/model_kernels.hpp)");
}

}  // namespace bikedyn::test
