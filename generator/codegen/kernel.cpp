#include "codegen/kernel.hpp"

#include <chrono>
#include <set>
#include <stdexcept>

namespace bikegen::codegen {

namespace {
constexpr int kKindStride = 1 << 20;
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

GeneratedKernel generate_kernel(const KernelSpec& spec, const SymbolRegistry& reg,
                                const std::map<std::string, double>* baked) {
  auto start = std::chrono::steady_clock::now();
  GeneratedKernel out;
  out.spec = spec;

  const GiNaC::ex time = reg.time();
  auto resolve = [&](const GiNaC::ex& s) -> ResolvedSymbol {
    if (s.is_equal(time)) return {-1};
    const SymbolInfo* info = reg.find(s);
    if (!info) throw std::logic_error("kernel " + spec.name + ": unknown symbol " +
                                      GiNaC::ex_to<GiNaC::symbol>(s).get_name());
    if (info->kind == SymbolKind::kSpeedRate)
      throw std::logic_error("kernel " + spec.name + ": speed rate " + info->name +
                             " left in an expression");
    if (baked && info->kind == SymbolKind::kParameter) {
      auto it = baked->find(info->name);
      return {0, true, it == baked->end() ? info->default_value : it->second};
    }
    return {static_cast<int>(info->kind) * kKindStride + info->index};
  };
  auto info_of = [&](int id) -> const SymbolInfo& {
    auto kind = static_cast<SymbolKind>(id / kKindStride);
    return reg.of(kind)[id % kKindStride];
  };

  ExprGraph g(resolve);
  std::vector<OutputArray> arrays;
  for (const auto& arr : spec.arrays) {
    if (static_cast<int>(arr.entries.size()) != arr.rows * arr.cols)
      throw std::logic_error("kernel " + spec.name + ": array " + arr.name + " has " +
                             std::to_string(arr.entries.size()) + " entries, expected " +
                             std::to_string(arr.rows * arr.cols));
    OutputArray a{arr.name, static_cast<int>(g.outputs().size()), static_cast<int>(arr.entries.size())};
    for (const auto& e : arr.entries) g.add_output(e);
    arrays.push_back(a);
  }
  g.optimise();
  out.code = print_c(g, arrays, [&](int id) -> std::string {
    if (id == -1) return "t";
    return symbol_alias(info_of(id));
  });

  std::set<std::string> used;
  for (int id : out.code.used_symbols) {
    if (id == -1) used.insert("t");
    else used.insert(symbol_argument(info_of(id).kind));
  }
  for (const char* a : {"t", "q", "u", "z", "inputs", "p", "a"})
    if (used.count(a)) out.used_arguments.push_back(a);
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace bikegen::codegen
