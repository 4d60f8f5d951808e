// Kernel descriptions (plain data) and their translation into printed C.
#pragma once

#include "codegen/c_printer.hpp"
#include "core/symbols.hpp"

#include <ginac/ginac.h>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace bikegen::codegen {

// One output array of a kernel: a column-major rows x cols matrix (cols = 1: a vector).
// Either its entries are given as expressions, or it is a Jacobian d of[i] / d wrt[j]
// that generate_kernels forms on the expression graph (entries empty).
struct KernelArray {
  std::string name;         // C name of the output pointer
  std::string description;
  int rows = 0;
  int cols = 1;
  std::vector<GiNaC::ex> entries;  // column-major
  std::vector<std::string> row_names, col_names;
  std::vector<GiNaC::ex> jacobian_of = {}, jacobian_wrt = {};  // a Jacobian formed on the graph
  bool graph_jacobian() const { return entries.empty() && !jacobian_of.empty() && !jacobian_wrt.empty(); }
};

// Forms the entries of a graph Jacobian with GiNaC's diff instead (the reference the tests
// evaluate); other arrays are left as they are.
void form_jacobian_with_ginac(KernelArray& a);

struct KernelSpec {
  std::string name;  // without the model prefix, e.g. "forcing_jac_q_u_z"
  std::string description;
  std::vector<KernelArray> arrays;
  bool takes_multiplier = false;  // extra `const double* a` argument after p (and terms)
  // The model's parameter-terms kernel, `int <m>_parameter_terms(const double* p, double* terms)`,
  // which generate_kernels adds itself (first) with one array, "terms".
  bool parameter_terms = false;
  // Outputs a caller may pass as NULL (all arrays when there are several).
  bool optional_outputs() const { return arrays.size() > 1; }
};

struct GeneratedKernel {
  KernelSpec spec;
  PrintedKernel code;
  std::vector<std::string> used_arguments;  // of t, q, u, z, inputs, p, terms, a
  double seconds = 0.0;                     // time spent in CSE and printing
  int extracted_pairs = 0;
  // Digest of the expressions the kernel computes (their graph fingerprints, before CSE)
  // and of its layout: equal digests, equal kernel.
  std::uint64_t digest = 0;
};

// The kernels of one model from one shared expression graph: one kernel per spec, in
// order, which reads the parameter terms it uses from `terms`, then the model's
// parameter-terms kernel (its subexpressions that depend on parameters only, computed
// once per parameter set; no terms when every parameter is baked). Every expression is
// converted once, every Jacobian is formed once on the graph (so a fused kernel and the
// kernel of one of its Jacobians share it), then each kernel is cut out of the graph, run
// through CSE and printed on its own. Symbols are read through `reg`. With `baked`, every
// parameter is replaced by its value there (or its default) and constant subexpressions
// are folded.
std::vector<GeneratedKernel> generate_kernels(const std::vector<KernelSpec>& specs, const SymbolRegistry& reg,
                                              const std::map<std::string, double>* baked = nullptr);
// One kernel alone (generate_kernels of one spec).
GeneratedKernel generate_kernel(const KernelSpec& spec, const SymbolRegistry& reg,
                                const std::map<std::string, double>* baked = nullptr);

// Parameter-only terms (ExprGraph::hoist_parameter_terms): term k of a model appears in
// its hot kernels as the symbol id kParameterTermBase + k, read from the kernel argument
// `const double* terms` (after p) into the local alias pt<k>. The ids lie above every
// SymbolKind's range (kind * 2^20 + index).
constexpr int kParameterTermBase = 32 << 20;
inline bool is_parameter_term(int id) { return id >= kParameterTermBase; }

// C spelling of a symbol's local alias, e.g. q_x, p_mR, t.
std::string symbol_alias(const SymbolInfo& s);
// Array argument and index of a symbol, e.g. "q", 0.
std::string symbol_argument(SymbolKind kind);

}  // namespace bikegen::codegen
