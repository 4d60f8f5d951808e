// The parameter terms of a generated model for a parameter vector (Model::parameter_terms,
// "Parameter terms" in the model's C header): what a test passes as `terms` when it calls
// a kernel directly.
#pragma once

#include <array>

namespace bikedyn::test {

template <class Model>
std::array<double, Model::kNtermsStorage> parameter_terms_of(const double* p) {
  std::array<double, Model::kNtermsStorage> terms{};
  Model::parameter_terms(p, terms.data());
  return terms;
}

}  // namespace bikedyn::test
