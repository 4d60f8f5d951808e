// A hash-consed expression DAG built from GiNaC expressions, independent of GiNaC's
// address-seeded hashes and operand order, and the common-subexpression elimination
// that runs on it.
//
// Determinism: every node carries a fingerprint computed only from its operator, its
// payload (symbol kind and index, number bits, exponent, function) and its arguments'
// fingerprints, with the arguments of sums and products sorted by fingerprint. Node ids
// are reassigned by a depth-first walk in fingerprint order before any optimisation, so
// everything printed depends on the expressions alone, never on GiNaC's run-to-run order.
#pragma once

#include <ginac/ginac.h>

#include <cstdint>
#include <functional>
#include <string>
#include <unordered_map>
#include <vector>

namespace bikegen::codegen {

enum class Op : std::uint8_t {
  kSymbol,   // payload: symbol id assigned by the SymbolResolver
  kNumber,   // value
  kAdd,      // commutative sum
  kMul,      // commutative product
  kPowInt,   // payload: integer exponent, args: base
  kSqrt,     // args: x
  kPowReal,  // args: base, exponent
  kFunc,     // payload: Function
};

enum class Function : int {
  kSin, kCos, kTan, kAsin, kAcos, kAtan, kAtan2, kExp, kLog, kAbs, kSign, kRamp, kStep,
};

struct Node {
  Op op = Op::kNumber;
  int payload = 0;
  double value = 0.0;
  std::vector<int> args;
  std::uint64_t fingerprint = 0;
};

// Maps GiNaC symbols to stable ids (the caller decides, e.g. kind * 65536 + index), or
// bakes them: a symbol with a value becomes that number.
struct ResolvedSymbol {
  int id = 0;
  bool baked = false;
  double value = 0.0;
};
using SymbolResolver = std::function<ResolvedSymbol(const GiNaC::ex& symbol)>;

class ExprGraph {
 public:
  explicit ExprGraph(SymbolResolver resolver);

  // Adds an output expression; returns its root node id.
  int add_output(const GiNaC::ex& e);
  const std::vector<int>& outputs() const { return outputs_; }
  const std::vector<Node>& nodes() const { return nodes_; }
  const Node& node(int id) const { return nodes_[id]; }

  // Renumbers nodes depth-first from the outputs in canonical argument order and drops
  // unreachable ones. Called by optimise(); exposed for tests.
  void canonicalise();
  // Extracts operand pairs shared by two or more sums or products, greedily, most
  // frequent first, ties broken by node id. Returns the number of pairs extracted.
  int extract_shared_pairs(int max_args_considered = 96);
  // Rewrites sums whose terms all share factors, or a numeric coefficient of one
  // magnitude, as products: a*x + a*y -> a*(x + y), 2*x - 2*y -> 2*(x - y). Only terms
  // used by that sum alone are split. Returns the number of sums rewritten.
  int factor_sums();
  // Re-creates the graph through the simplifying constructors (after in-place rewrites).
  void rebuild();
  // canonicalise, factor_sums, rebuild, canonicalise, extract_shared_pairs.
  void optimise();

  int number(double v);
  int symbol(int id);

 private:
  int convert(const GiNaC::ex& e);
  int make(Node n);  // hash-conses; sorts args of commutative ops by fingerprint; folds constants
  int make_add(std::vector<int> args);
  int make_mul(std::vector<int> args);
  int make_pow_int(int base, int k);
  int make_function(Function f, std::vector<int> args);
  // (numeric coefficient, fingerprint of the rest) of a term of a sum.
  std::pair<double, std::uint64_t> split_coefficient(int id) const;
  void sort_args(std::vector<int>& args) const;
  bool less(int a, int b) const;  // canonical order (fingerprint, then structure)
  static std::uint64_t fingerprint_of(const Node& n, const std::vector<Node>& nodes);

  struct KeyHash {
    std::size_t operator()(const Node& n) const;
  };
  struct KeyEq {
    bool operator()(const Node& a, const Node& b) const;
  };

  SymbolResolver resolver_;
  std::vector<Node> nodes_;
  std::vector<int> outputs_;
  std::unordered_map<Node, int, KeyHash, KeyEq> interned_;
  std::unordered_map<const GiNaC::basic*, int> memo_;
  std::vector<GiNaC::ex> keep_alive_;
};

bool is_commutative(Op op);

}  // namespace bikegen::codegen
