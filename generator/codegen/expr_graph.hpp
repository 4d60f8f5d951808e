// A hash-consed expression DAG built from GiNaC expressions, independent of GiNaC's
// address-seeded hashes and operand order, and the common-subexpression elimination
// that runs on it.
//
// Determinism: every node carries a fingerprint computed only from its operator, its
// payload (symbol kind and index, number bits, exponent, function) and its arguments'
// fingerprints, with the arguments of sums and products sorted by fingerprint. Node ids
// are reassigned by a depth-first walk in fingerprint order before any optimisation, so
// everything printed depends on the expressions alone, never on GiNaC's run-to-run order.
//
// Differentiation: derivatives are formed on the graph itself (forward mode, memoised per
// node and variable, or reverse mode, one sweep per output), through the same simplifying
// constructors, so a derivative shares every subexpression the graph already has and
// nothing is differentiated twice. GiNaC's diff, which the graph replaces here, re-walks
// shared subexpressions and throws and catches an exception inside every sin, cos and
// project function it meets (it tries an explicit derivative first).
#pragma once

#include <ginac/ginac.h>

#include <cstdint>
#include <functional>
#include <map>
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
  // Rewrites an optimised graph in place (hoisting parameter-only terms after CSE).
  friend class ParameterTerms;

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
  // used by that sum alone are split. Returns the number of sums rewritten; marks them in
  // `rewritten_nodes` if given.
  int factor_sums(std::vector<char>* rewritten_nodes = nullptr);
  // Distributes common factors out of parts of sums, greedily, the factor that the most
  // terms share first: a x + a y + b z -> a (x + y) + b z, and so on inside (x + y). Only
  // products used by that sum alone are split. Re-creates the outputs through the
  // constructors; returns the number of factorings. Needs a canonicalised graph.
  int distribute_sums();
  // Re-creates the graph through the simplifying constructors (after in-place rewrites):
  // every node, or with `rewritten`, those nodes and the ones above a node that changed.
  void rebuild(const std::vector<char>* rewritten = nullptr);
  // canonicalise, factor_sums, rebuild, canonicalise, extract_shared_pairs.
  void optimise(bool distribute = false);

  int number(double v);
  int symbol(int id);
  // Converts an expression into the graph without making it an output; returns its node.
  int add_expression(const GiNaC::ex& e) { return convert(e); }

  // d(node)/d(symbol `var`), forward mode, memoised per (node, var). The rules are GiNaC's
  // (sin, cos, tan, asin, acos, atan, atan2, exp, log, integer and real powers, sqrt),
  // and the project's non-smooth functions differentiate as core/nonsmooth.hpp states:
  // d|x| = sign(x) dx, d max(x, 0) = step(x) dx, d sign(x) = d step(x) = 0, so the value
  // at the kink is the stated one (0), never 0/0.
  int derivative(int node, int var);
  // Gradient of `node` with respect to the symbols `vars`, reverse mode: one sweep from
  // the node to the symbols, accumulating adjoints. Memoised per (node, vars).
  std::vector<int> gradient(int node, const std::vector<int>& vars);
  enum class JacobianMode { kForward, kReverse, kElimination };
  // The Jacobian differentiated on the code list of `f` rather than on its flattened graph:
  // f alone is optimised (CSE, pair extraction), its temporaries become vertices that the
  // constructors do not flatten into their users, the Jacobian is formed there in `mode`, and
  // the entries are brought back into this graph (flattened again, as any expression). See
  // jacobian_elimination.cpp for why. One code list, one Jacobian per mode of `modes`.
  std::vector<std::vector<int>> jacobian_on_code(const std::vector<int>& f, const std::vector<int>& vars,
                                                 const std::vector<JacobianMode>& modes);
  // Column-major Jacobian d f[i] / d vars[j]: forward mode (derivative() of every entry,
  // one sweep per variable), reverse mode (gradient() of every output) or vertex
  // elimination in Markowitz order (jacobian_by_elimination). All give the same values;
  // which gives less code after CSE depends on the Jacobian (see generate_kernels, which
  // tries them all).
  std::vector<int> jacobian(const std::vector<int>& f, const std::vector<int>& vars, JacobianMode mode);
  // Column-major Jacobian by vertex elimination on the linearised graph, the vertex of
  // smallest (in-degree x out-degree) first (jacobian_elimination.cpp).
  std::vector<int> jacobian_by_elimination(const std::vector<int>& f, const std::vector<int>& vars);
  // Zero equivalence by evaluation: each root (a Jacobian entry) is evaluated, with its
  // derivatives with respect to the values of the non-smooth functions it contains, at
  // two generic points (symbols at fixed pseudo-random values in [0.35, 0.85], every
  // nabs, nsign, nramp, nstep as a free value in [0.5, 1.5], unrelated to its argument).
  // A root that vanishes there is identically zero and becomes 0; a root that does not
  // change with the value of some non-smooth function it contains gets that function
  // replaced by 0. Both are exact: a rational expression in the symbols and the free
  // values that vanishes at generic points vanishes identically (the threshold, 1e-12 of
  // the sum of the magnitudes of its terms, is far above the rounding and far below what
  // a non-zero value reaches by chance at two points), and what holds for free
  // values holds for the functions' true values. (Evaluated in long double; parameters must
  // be symbols, not baked numbers, whose range of magnitudes the threshold is not made
  // for.) It catches what no rewriting of the
  // expression sees, such as a contact point that does not move when the wheel spins
  // about its axle: d(v_contact)/d(omega_axle) is a sum of quaternion terms that cancel
  // only after expansion, and its rounding residue, multiplied by sign(v), was what the
  // kernel computed instead of 0 for a wheel in the air.
  // Returns the roots, simplified; counts in `zeroed` and `substituted` if given.
  std::vector<int> simplify_identities(const std::vector<int>& roots, int* zeroed = nullptr,
                                       int* substituted = nullptr);
  // The roots re-created through the constructors with the nodes of `replace` (node ->
  // node) replaced, e.g. parameters by their values, which then fold.
  std::vector<int> substitute_all(const std::vector<int>& roots, const std::unordered_map<int, int>& replace);
  // A graph holding only the nodes reachable from `roots`, which become its outputs in
  // order (for a kernel cut out of a model's shared graph).
  ExprGraph extract(const std::vector<int>& roots) const;

 private:
  int convert(const GiNaC::ex& e);
  // Copies node `root` of `src` (and what it depends on) into this graph; `map` holds the
  // copies made so far (src node -> node here, -1 none). `structural`: through make(), which
  // keeps a product inside a product (src may be an optimised graph, whose pair nodes are
  // such); otherwise through the simplifying constructors.
  int import(const ExprGraph& src, int root, std::vector<int>& map, bool structural);
  int make(Node n);  // hash-conses; sorts args of commutative ops by fingerprint; folds constants
  int make_add(std::vector<int> args);
  int make_mul(std::vector<int> args);
  int make_pow_int(int base, int k);
  int make_function(Function f, std::vector<int> args);
  // (numeric coefficient, fingerprint of the rest) of a term of a sum.
  std::pair<double, std::uint64_t> split_coefficient(int id) const;
  int make_sqrt(int x);
  // Re-creates `root` through the constructors with the nodes of `replace` replaced.
  int substitute(int root, const std::unordered_map<int, int>& replace);
  int remake(const Node& n, std::vector<int> args);
  // d f(x)/dx for a one-argument function node `id` = f(x); atan2 separately.
  int function_derivative(int id);
  // The partial derivatives of node `id` with respect to each of its arguments that `dep`
  // (from dependence()) marks dependent, as (argument, partial) pairs, one per occurrence;
  // reverse mode and vertex elimination share them.
  std::vector<std::pair<int, int>> local_partials(int id, const std::vector<char>& dep);
  // Marks the nodes reachable from `roots` that depend on any symbol in `vars`.
  std::vector<char> dependence(const std::vector<int>& roots, const std::vector<int>& vars) const;
  void sort_args(std::vector<int>& args) const;
  bool less(int a, int b) const;  // canonical order (fingerprint, then structure)
  static std::uint64_t fingerprint_of(const Node& n, const std::vector<Node>& nodes);

  struct KeyHash {
    std::size_t operator()(const Node& n) const;
  };
  struct KeyEq {
    bool operator()(const Node& a, const Node& b) const;
  };

  // Hash-consing: the id of the node equal to `n` (hash `h`, KeyHash's), or -1; and
  // entering node `id` under hash `h` (unless a node equal to it is already in).
  int find_interned(const Node& n, std::uint64_t h) const;
  void intern(int id, std::uint64_t h);
  void clear_interned();

  SymbolResolver resolver_;
  // make_add and make_mul flatten only arguments with ids from here on: nodes below it are
  // the temporaries of a code list (jacobian_on_code), kept whole as vertices.
  int opaque_below_ = 0;
  std::vector<Node> nodes_;
  std::vector<int> outputs_;
  // The hash-consing table: node ids in open-addressed slots (linear probing, a power-of-two
  // size at most half full), with the hash each was entered under, compared against
  // nodes_. (A map keyed on Node held a second copy of every node's arguments: an
  // allocation per node made and per node copied into a graph.)
  std::vector<int> interned_slots_;  // node id, -1 empty
  std::vector<std::uint64_t> interned_hashes_;
  std::size_t interned_count_ = 0;
  // Nodes that factor_sums rewrote in place, under the contents they were entered with: a
  // constructor asked for those contents is given the rewritten node, which is equal in
  // value (as it was when the table held copies of the nodes).
  std::unordered_map<Node, int, KeyHash, KeyEq> rewritten_keys_;
  std::unordered_map<const GiNaC::basic*, int> memo_;
  // Derivative memo: per variable (symbol id), d(node)/d(var) by node id, -1 unknown.
  std::unordered_map<int, std::vector<int>> derivatives_;
  std::map<std::pair<int, std::vector<int>>, std::vector<int>> gradients_;
  std::vector<GiNaC::ex> keep_alive_;
};

bool is_commutative(Op op);

// The hash the fingerprints are built with (fixed across runs and platforms), for digests
// of what was generated: mixes `v` into `h`, or every byte of `s` (and its length).
std::uint64_t fingerprint_mix(std::uint64_t h, std::uint64_t v);
std::uint64_t fingerprint_mix(std::uint64_t h, const std::string& s);

}  // namespace bikegen::codegen
