#include "codegen/kernel.hpp"

#include "codegen/parameter_terms.hpp"

#include <algorithm>
#include <chrono>
#include <functional>
#include <optional>
#include <unordered_map>
#include <set>
#include <stdexcept>

namespace bikegen::codegen {

namespace {

constexpr double kTrialMargin = 1.15;
// A kernel's plain optimisation (without distribute_sums) is run only when the distributed
// one is within this factor of the operations to beat: over every trial of all models the plain
// one was at most 7.2 % below the distributed one (so it cannot win from further off).
constexpr double kPlainMargin = 1.08;
// The joint elimination of a fused kernel is optimised only when it has no more operations
// before CSE than the separate Jacobians: with the code-list candidates and distributed sums
// it lost after CSE in every model (by 3 % to 17 %), at raw ratios from 0.915 to 1.249.
constexpr double kJointMargin = 1.0;

// Operations of the nodes reachable from `roots` as they stand, before CSE: a sum or
// product of n terms counts n - 1, every other operation 1.
long operations_before_cse(const ExprGraph& g, const std::vector<int>& roots) {
  std::vector<char> seen(g.nodes().size(), 0);
  std::vector<int> stack(roots.begin(), roots.end());
  long ops = 0;
  while (!stack.empty()) {
    const int id = stack.back();
    stack.pop_back();
    if (seen[id]) continue;
    seen[id] = 1;
    const Node& n = g.node(id);
    if (n.op == Op::kAdd || n.op == Op::kMul) ops += static_cast<long>(n.args.size()) - 1;
    else if (n.op != Op::kSymbol && n.op != Op::kNumber) ops += 1;
    for (int a : n.args)
      if (!seen[a]) stack.push_back(a);
  }
  return ops;
}

constexpr int kKindStride = 1 << 20;

// Optimises `g` twice, as it is and with sums distributed (ExprGraph::distribute_sums), and
// keeps the one with fewer operations once printed: the plain one on a tie, so that a kernel
// the distribution does not help stays as it was. (Distributing takes the tyred bicycle's
// step_jacobians from 6,495 to 6,108 operations, but gives some small kernels a few more,
// e.g. wheel_vax's forcing_jac_q_u_z 1,108 -> 1,130.) Returns the kept graph's code. With
// `to_beat` (the fewest operations of the candidates tried before), a distributed graph beyond
// kPlainMargin of it is returned as it is: neither way would be kept.
PrintedKernel optimise_fewest(ExprGraph& g, const std::vector<OutputArray>& layout,
                              const std::function<std::string(int)>& symbol_name, long to_beat = -1) {
  ExprGraph distributed = g;
  distributed.optimise(true);
  PrintedKernel code = print_c(distributed, layout, symbol_name);
  if (to_beat >= 0 && code.ops.total() > kPlainMargin * to_beat) {
    g = std::move(distributed);
    return code;
  }
  g.optimise(false);
  PrintedKernel plain = print_c(g, layout, symbol_name);
  if (code.ops.total() >= plain.ops.total()) return plain;
  g = std::move(distributed);
  return code;
}
}

std::string symbol_argument(SymbolKind kind) {
  switch (kind) {
    case SymbolKind::kCoordinate: return "q";
    case SymbolKind::kSpeed: return "u";
    case SymbolKind::kState: return "z";
    case SymbolKind::kInput: return "inputs";
    case SymbolKind::kParameter: return "p";
    case SymbolKind::kAuxiliary: return "a";
    case SymbolKind::kTime: return "t";
    case SymbolKind::kSpeedRate: break;
  }
  throw std::logic_error("symbol kind without a kernel argument");
}

std::string symbol_alias(const SymbolInfo& s) {
  switch (s.kind) {
    case SymbolKind::kCoordinate: return "q_" + s.name;
    case SymbolKind::kSpeed: return "u_" + s.name;
    case SymbolKind::kState: return "z_" + s.name;
    case SymbolKind::kInput: return "in_" + s.name;
    case SymbolKind::kParameter: return "p_" + s.name;
    case SymbolKind::kAuxiliary: return s.name;
    default: break;
  }
  throw std::logic_error("symbol '" + s.name + "' of kind " + kind_name(s.kind) +
                         " cannot appear in a kernel");
}

void form_jacobian_with_ginac(KernelArray& a) {
  if (!a.graph_jacobian()) return;
  a.entries.reserve(a.jacobian_of.size() * a.jacobian_wrt.size());
  for (const auto& v : a.jacobian_wrt)
    for (const auto& e : a.jacobian_of) a.entries.push_back(e.diff(GiNaC::ex_to<GiNaC::symbol>(v)));
}

std::vector<GeneratedKernel> generate_kernels(const std::vector<KernelSpec>& specs, const SymbolRegistry& reg,
                                              const std::map<std::string, double>* baked) {
  const GiNaC::ex time = reg.time();
  std::string current;  // kernel being converted, for error messages
  auto resolve = [&](const GiNaC::ex& s) -> ResolvedSymbol {
    if (s.is_equal(time)) return {-1};
    const SymbolInfo* info = reg.find(s);
    if (!info) throw std::logic_error("kernel " + current + ": unknown symbol " +
                                      GiNaC::ex_to<GiNaC::symbol>(s).get_name());
    if (info->kind == SymbolKind::kSpeedRate)
      throw std::logic_error("kernel " + current + ": speed rate " + info->name +
                             " left in an expression");
    // Parameters stay symbols in the graph even when baked: derivatives and the identities
    // of simplify_identities are found with every parameter at a generic value (baked
    // values span many orders of magnitude, which the zero test's relative threshold must
    // not face), then the values are substituted and folded (bake below).
    return {static_cast<int>(info->kind) * kKindStride + info->index};
  };
  auto info_of = [&](int id) -> const SymbolInfo& {
    auto kind = static_cast<SymbolKind>(id / kKindStride);
    return reg.of(kind)[id % kKindStride];
  };

  const auto symbol_name = [&](int id) -> std::string {
    if (id == -1) return "t";
    if (is_parameter_term(id)) return "pt" + std::to_string(id - kParameterTermBase);
    return symbol_alias(info_of(id));
  };

  // The model's graph: every kernel's outputs as nodes, every Jacobian formed on it once.
  // An array is either a list of nodes or one of the Jacobians.
  ExprGraph model(resolve);
  struct Jacobian {
    std::vector<int> f, vars;
    std::vector<int> entries;   // column-major, in the chosen mode
    std::string trial_array;    // the array name its trial was printed with
    PrintedKernel trial;        // the chosen mode's code, alone
    std::optional<ExprGraph> trial_graph;  // and its optimised graph, before hoisting
  };
  std::vector<Jacobian> jacobians;
  std::map<std::pair<std::vector<int>, std::vector<int>>, std::size_t> jacobian_of;
  struct ArrayRoots {
    std::vector<int> nodes;
    int jacobian = -1;
  };
  std::vector<std::vector<ArrayRoots>> arrays(specs.size());
  std::vector<std::vector<OutputArray>> layouts(specs.size());
  for (std::size_t k = 0; k < specs.size(); ++k) {
    const KernelSpec& spec = specs[k];
    current = spec.name;
    int offset = 0;
    for (const auto& arr : spec.arrays) {
      const bool jac = arr.graph_jacobian();
      const std::size_t size = jac ? arr.jacobian_of.size() * arr.jacobian_wrt.size() : arr.entries.size();
      if (static_cast<int>(size) != arr.rows * arr.cols ||
          (jac && (static_cast<int>(arr.jacobian_of.size()) != arr.rows ||
                   static_cast<int>(arr.jacobian_wrt.size()) != arr.cols)))
        throw std::logic_error("kernel " + spec.name + ": array " + arr.name + " has " + std::to_string(size) +
                               " entries, expected " + std::to_string(arr.rows) + " x " + std::to_string(arr.cols));
      layouts[k].push_back({arr.name, offset, static_cast<int>(size), jac});
      offset += static_cast<int>(size);
      ArrayRoots a;
      if (!jac) {
        for (const auto& e : arr.entries) a.nodes.push_back(model.add_expression(e));
        arrays[k].push_back(std::move(a));
        continue;
      }
      Jacobian j;
      for (const auto& e : arr.jacobian_of) j.f.push_back(model.add_expression(e));
      for (const auto& v : arr.jacobian_wrt) {
        if (!GiNaC::is_a<GiNaC::symbol>(v))
          throw std::logic_error("kernel " + spec.name + ": array " + arr.name + " differentiates with respect to " +
                                 "a non-symbol");
        const ResolvedSymbol r = resolve(v);
        if (baked && static_cast<SymbolKind>(r.id / kKindStride) == SymbolKind::kParameter)
          throw std::logic_error("kernel " + spec.name + ": array " + arr.name + " differentiates with respect to " +
                                 "a baked parameter");
        j.vars.push_back(r.id);
      }
      auto [it, inserted] = jacobian_of.try_emplace({j.f, j.vars}, jacobians.size());
      if (inserted) {
        // Trials are printed under the name of a kernel that is this Jacobian alone, so
        // that kernel reuses the chosen trial as it is.
        j.trial_array = arr.name;
        jacobians.push_back(std::move(j));
      }
      if (spec.arrays.size() == 1) jacobians[it->second].trial_array = arr.name;
      a.jacobian = static_cast<int>(it->second);
      arrays[k].push_back(std::move(a));
    }
  }

  // Forward mode, reverse mode or vertex elimination, per Jacobian: all are formed on the
  // graph (cheap), each run alone through CSE and printed, and the one with the fewest
  // operations is kept (in that order on a tie). None wins everywhere: elimination needs
  // the fewest for the tyred bicycle's df/d(q,u,z) (9 x 23: 4,431 against 5,259 reverse
  // and 6,344 forward), reverse for its dg/d(q,u,z) (4 x 23: 2,440 against 2,957 and
  // 4,039), forward for d(M a)/dq (9 x 10: 571 against 637 and 995), and the count before
  // CSE does not tell them apart (dg/d(q,u,z): reverse counts 1.033 times elimination's
  // before CSE and 17 % fewer after). It does tell the clear losers: a candidate with more
  // than kTrialMargin times the fewest operations before CSE is not tried. Over the 36 Jacobians of all models every winner
  // was within 1.035 of the fewest, and every candidate beyond 1.3 lost after CSE (by
  // 0.5 % to 2.3 times), so the margin changes no generated byte; it skips the largest
  // trials and cut the instructions of a whole regeneration from 7.39 G to 5.92 G.
  // The same three modes on the code list of f (ExprGraph::jacobian_on_code) are three more
  // candidates: reverse mode there wins dg/d(q,u,z) (1,878), forward mode d(M a)/dq (412),
  // elimination there the single wheels' Jacobians. With them every winner was within 1.094
  // of the fewest operations before CSE, so the margin is now 1.15 (1.3 and 1.12 give the
  // same bytes); the six trials would otherwise double the regeneration time.
  // With `baked`, every parameter's node is replaced by its value, constants folding on the
  // way up (one substitution for the whole graph, so shared nodes stay shared).
  std::unordered_map<int, int> baked_values;
  if (baked)
    for (const auto& s : reg.of(SymbolKind::kParameter)) {
      auto it = baked->find(s.name);
      baked_values.emplace(model.symbol(static_cast<int>(SymbolKind::kParameter) * kKindStride + s.index),
                           model.number(it == baked->end() ? s.default_value : it->second));
    }
  auto bake = [&](std::vector<int> nodes) {
    if (baked) nodes = model.substitute_all(nodes, baked_values);
    return nodes;
  };
  for (auto& a : arrays)
    for (auto& r : a) r.nodes = bake(r.nodes);
  for (auto& j : jacobians) {
    const std::vector<OutputArray> layout{{j.trial_array, 0, static_cast<int>(j.f.size() * j.vars.size()), true}};
    auto trial = [&](const std::vector<int>& entries, std::optional<ExprGraph>& g, long to_beat) {
      g.emplace(model.extract(entries));
      return optimise_fewest(*g, layout, symbol_name, to_beat);
    };
    std::vector<std::vector<int>> candidates;
    std::vector<long> raw;
    for (auto mode : {ExprGraph::JacobianMode::kForward, ExprGraph::JacobianMode::kReverse,
                      ExprGraph::JacobianMode::kElimination}) {
      candidates.push_back(model.jacobian(j.f, j.vars, mode));
      raw.push_back(operations_before_cse(model, candidates.back()));
    }
    for (auto& c : model.jacobian_on_code(j.f, j.vars,
                                          {ExprGraph::JacobianMode::kForward, ExprGraph::JacobianMode::kReverse,
                                           ExprGraph::JacobianMode::kElimination})) {
      raw.push_back(operations_before_cse(model, c));
      candidates.push_back(std::move(c));
    }
    const long fewest = *std::min_element(raw.begin(), raw.end());
    bool first = true;
    for (std::size_t c = 0; c < candidates.size(); ++c) {
      if (raw[c] > kTrialMargin * fewest) continue;
      const std::vector<int> entries = bake(model.simplify_identities(candidates[c]));
      if (!first && entries == j.entries) continue;
      std::optional<ExprGraph> graph;
      PrintedKernel printed = trial(entries, graph, first ? -1 : static_cast<long>(j.trial.ops.total()));
      if (first || printed.ops.total() < j.trial.ops.total()) {
        j.entries = entries;
        j.trial = std::move(printed);
        j.trial_graph = std::move(graph);
      }
      first = false;
    }
  }

  // Parameter-only terms (issue 9, point 3), hoisted from each kernel's optimised graph
  // into one table for the model (codegen/parameter_terms.hpp); none when every parameter
  // is baked. The kernels are printed once the table is numbered.
  const auto is_parameter = [](int id) {
    return id >= 0 && id / kKindStride == static_cast<int>(SymbolKind::kParameter);
  };
  ParameterTerms hoisting(resolve, is_parameter, kParameterTermBase);
  std::vector<std::optional<ExprGraph>> graphs(specs.size());
  std::vector<double> seconds(specs.size(), 0.0);
  // A kernel of several Jacobians (the fused step_jacobians) also tries them formed
  // together: one vertex elimination over all their functions and variables, so that what
  // the functions share (the tyre's slip: both the force and its relaxation use it) is
  // multiplied out once. Kept, in graphs[k] and `roots`, when CSE makes it cheaper.
  auto try_joint_elimination = [&](std::size_t k, std::vector<int>& roots) {
    std::vector<int> joint_f, joint_vars;
    int jacobian_arrays = 0;
    for (const auto& a : arrays[k]) {
      if (a.jacobian < 0) continue;
      ++jacobian_arrays;
      const Jacobian& j = jacobians[a.jacobian];
      joint_f.insert(joint_f.end(), j.f.begin(), j.f.end());
      for (int v : j.vars)
        if (std::find(joint_vars.begin(), joint_vars.end(), v) == joint_vars.end()) joint_vars.push_back(v);
    }
    if (jacobian_arrays < 2) return;
    const std::vector<int> joint =
        bake(model.simplify_identities(model.jacobian(joint_f, joint_vars, ExprGraph::JacobianMode::kElimination)));
    std::vector<int> joint_roots;
    std::size_t row0 = 0;
    for (const auto& a : arrays[k]) {
      if (a.jacobian < 0) {
        joint_roots.insert(joint_roots.end(), a.nodes.begin(), a.nodes.end());
        continue;
      }
      const Jacobian& j = jacobians[a.jacobian];
      for (int v : j.vars) {
        const std::size_t col = std::find(joint_vars.begin(), joint_vars.end(), v) - joint_vars.begin();
        for (std::size_t i = 0; i < j.f.size(); ++i) joint_roots.push_back(joint[col * joint_f.size() + row0 + i]);
      }
      row0 += j.f.size();
    }
    const long joint_raw = operations_before_cse(model, joint_roots), separate_raw = operations_before_cse(model, roots);
    if (joint_raw > kJointMargin * separate_raw) return;
    const long separate_ops = print_c(*graphs[k], layouts[k], symbol_name).ops.total();
    ExprGraph gj = model.extract(joint_roots);
    const long joint_ops = optimise_fewest(gj, layouts[k], symbol_name, separate_ops).ops.total();
    if (joint_ops < separate_ops) {
      graphs[k].emplace(std::move(gj));
      roots = std::move(joint_roots);
    }
  };
  std::vector<GeneratedKernel> out;
  for (std::size_t k = 0; k < specs.size(); ++k) {
    auto start = std::chrono::steady_clock::now();
    GeneratedKernel gk;
    gk.spec = specs[k];
    std::vector<int> roots;
    for (const auto& a : arrays[k]) {
      const auto& nodes = a.jacobian >= 0 ? jacobians[a.jacobian].entries : a.nodes;
      roots.insert(roots.end(), nodes.begin(), nodes.end());
    }
    const bool alone = arrays[k].size() == 1 && arrays[k][0].jacobian >= 0 &&
                       jacobians[arrays[k][0].jacobian].trial_array == specs[k].arrays[0].name;
    if (alone && baked) {
      gk.code = jacobians[arrays[k][0].jacobian].trial;
    } else {
      // A kernel that is one Jacobian alone starts from its trial's optimised graph (the
      // trial was printed without terms).
      if (alone) {
        graphs[k].emplace(*jacobians[arrays[k][0].jacobian].trial_graph);
      } else {
        graphs[k].emplace(model.extract(roots));
        optimise_fewest(*graphs[k], layouts[k], symbol_name);
        try_joint_elimination(k, roots);
      }
      if (!baked) hoisting.hoist(*graphs[k]);
    }
    std::uint64_t digest = fingerprint_mix(0, specs[k].name + "\n" + specs[k].description);
    digest = fingerprint_mix(digest, specs[k].takes_multiplier);
    for (const auto& arr : specs[k].arrays)
      digest = fingerprint_mix(digest, arr.name + ":" + std::to_string(arr.rows) + "x" + std::to_string(arr.cols));
    for (int r : roots) digest = fingerprint_mix(digest, model.node(r).fingerprint);
    gk.digest = digest;
    seconds[k] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    out.push_back(std::move(gk));
  }
  std::vector<ExprGraph*> hoisted;
  for (auto& g : graphs)
    if (g) hoisted.push_back(&*g);
  const std::vector<int> terms = hoisting.number_terms(hoisted);
  for (std::size_t k = 0; k < specs.size(); ++k) {
    auto start = std::chrono::steady_clock::now();
    GeneratedKernel& gk = out[k];
    if (graphs[k]) gk.code = print_c(*graphs[k], layouts[k], symbol_name);
    graphs[k].reset();
    // The code depends on the numbers of the terms it reads, too.
    for (int id : gk.code.used_symbols)
      if (is_parameter_term(id))
        gk.digest = fingerprint_mix(fingerprint_mix(gk.digest, static_cast<std::uint64_t>(id)),
                                    hoisting.graph().node(terms.at(id - kParameterTermBase)).fingerprint);
    std::set<std::string> used;
    for (int id : gk.code.used_symbols) {
      if (id == -1) used.insert("t");
      else if (is_parameter_term(id)) used.insert("terms");
      else used.insert(symbol_argument(info_of(id).kind));
    }
    for (const char* a : {"t", "q", "u", "z", "inputs", "p", "terms", "a"})
      if (used.count(a)) gk.used_arguments.push_back(a);
    gk.seconds = seconds[k] + std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  // The parameter-terms kernel last, so that out[k] stays the kernel of specs[k].
  {
    auto start = std::chrono::steady_clock::now();
    GeneratedKernel gk;
    gk.spec.name = "parameter_terms";
    gk.spec.description =
        "Subexpressions of the kernels that depend on parameters only, computed once per parameter set: "
        "the `terms` argument of every other kernel of the model";
    gk.spec.parameter_terms = true;
    KernelArray arr;
    arr.name = "terms";
    arr.description = "the parameter terms";
    arr.rows = static_cast<int>(terms.size());
    gk.spec.arrays.push_back(arr);
    std::uint64_t digest = fingerprint_mix(0, gk.spec.name + "\n" + gk.spec.description);
    for (int r : terms) digest = fingerprint_mix(digest, hoisting.graph().node(r).fingerprint);
    gk.digest = digest;
    const std::vector<OutputArray> layout{{arr.name, 0, arr.rows, false}};
    if (terms.empty()) {
      gk.code.assignments.emplace_back();
      gk.code.stored.emplace_back();
    } else {
      ExprGraph g = hoisting.graph().extract(terms);
      gk.code = optimise_fewest(g, layout, symbol_name);
    }
    for (int id : gk.code.used_symbols)
      if (id == -1 || is_parameter_term(id) || info_of(id).kind != SymbolKind::kParameter)
        throw std::logic_error("parameter terms: a term depends on something other than parameters");
    if (!gk.code.used_symbols.empty()) gk.used_arguments.push_back("p");
    gk.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    out.push_back(std::move(gk));
  }
  return out;
}

GeneratedKernel generate_kernel(const KernelSpec& spec, const SymbolRegistry& reg,
                                const std::map<std::string, double>* baked) {
  return generate_kernels({spec}, reg, baked).front();
}

}  // namespace bikegen::codegen
