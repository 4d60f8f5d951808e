// A generated kernel as one callable on a KernelPoint, whatever the number of its output
// arrays and whether it takes the auxiliary vector a: the signature is read from the
// function pointer, so the generated list of kernels (tests/support/model_list.hpp.in)
// needs nothing but the kernel's name.
#pragma once

#include "finite_differences.hpp"

#include <array>
#include <cstddef>
#include <functional>
#include <string>
#include <type_traits>
#include <utility>

namespace bikedyn::test {

struct GeneratedKernel {
  std::string name;      // without the model prefix, e.g. "forcing_jac_q_u_z"
  int arrays = 0;        // output arrays
  bool takes_a = false;  // an auxiliary vector a (e.g. of d(M a)/dq) before the outputs
  // out[i] is the i-th output array.
  std::function<int(const KernelPoint&, double* const* out)> call;
};

template <class... Out>
using OnlyOutputs = std::enable_if_t<(std::is_same_v<Out, double*> && ...), int>;

// Every call computes the model's parameter terms from x.p first (the kernels read them
// through `terms`), so a point whose p is changed is evaluated with its own terms.
template <class Model, class F, std::size_t... I>
int call_outputs(F f, const KernelPoint& x, double* const* o, std::index_sequence<I...>) {
  std::array<double, Model::kNtermsStorage> terms{};
  Model::parameter_terms(x.p.data(), terms.data());
  return f(x.t, x.q.data(), x.u.data(), x.z.data(), x.inputs.data(), x.p.data(), terms.data(), o[I]...);
}
template <class Model, class F, std::size_t... I>
int call_a_outputs(F f, const KernelPoint& x, double* const* o, std::index_sequence<I...>) {
  std::array<double, Model::kNtermsStorage> terms{};
  Model::parameter_terms(x.p.data(), terms.data());
  return f(x.t, x.q.data(), x.u.data(), x.z.data(), x.inputs.data(), x.p.data(), terms.data(), x.a.data(),
           o[I]...);
}

// The fixed argument order of every kernel (CONVENTIONS.md): t, q, u, z, inputs, p, terms,
// then the outputs; a kernel that takes a has it after terms.
template <class Model, class... Out, OnlyOutputs<Out...> = 0>
GeneratedKernel generated_kernel(const char* name, int (*f)(double, const double*, const double*, const double*,
                                                            const double*, const double*, const double*, Out...)) {
  return {name, static_cast<int>(sizeof...(Out)), false, [f](const KernelPoint& x, double* const* o) {
            return call_outputs<Model>(f, x, o, std::index_sequence_for<Out...>{});
          }};
}
template <class Model, class... Out, OnlyOutputs<Out...> = 0>
GeneratedKernel generated_kernel(const char* name, int (*f)(double, const double*, const double*, const double*,
                                                            const double*, const double*, const double*,
                                                            const double*, Out...)) {
  return {name, static_cast<int>(sizeof...(Out)), true, [f](const KernelPoint& x, double* const* o) {
            return call_a_outputs<Model>(f, x, o, std::index_sequence_for<Out...>{});
          }};
}

}  // namespace bikedyn::test
