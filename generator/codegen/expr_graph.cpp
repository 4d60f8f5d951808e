#include "codegen/expr_graph.hpp"

#include "core/nonsmooth.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <map>
#include <queue>
#include <set>
#include <stdexcept>
#include <tuple>
#include <typeinfo>

namespace bikegen::codegen {

using GiNaC::ex;
using GiNaC::ex_to;
using GiNaC::is_a;
using GiNaC::numeric;

namespace {

std::uint64_t mix(std::uint64_t h, std::uint64_t v) {
  // splitmix64 finaliser over the running hash: fixed across runs and platforms.
  std::uint64_t x = h ^ (v + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2));
  x ^= x >> 30;
  x *= 0xbf58476d1ce4e5b9ULL;
  x ^= x >> 27;
  x *= 0x94d049bb133111ebULL;
  x ^= x >> 31;
  return x;
}

std::uint64_t double_bits(double v) {
  if (v == 0.0) v = 0.0;  // -0.0 and 0.0 are one number here
  std::uint64_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

struct FunctionName {
  const char* ginac;
  Function f;
};
const FunctionName kFunctions[] = {
    {"sin", Function::kSin},   {"cos", Function::kCos},     {"tan", Function::kTan},
    {"asin", Function::kAsin}, {"acos", Function::kAcos},   {"atan", Function::kAtan},
    {"atan2", Function::kAtan2}, {"exp", Function::kExp},   {"log", Function::kLog},
    {"nabs", Function::kAbs},  {"nsign", Function::kSign},  {"nramp", Function::kRamp},
    {"nstep", Function::kStep},
};

}  // namespace

bool is_commutative(Op op) { return op == Op::kAdd || op == Op::kMul; }

std::uint64_t fingerprint_mix(std::uint64_t h, std::uint64_t v) { return mix(h, v); }

std::uint64_t fingerprint_mix(std::uint64_t h, const std::string& s) {
  h = mix(h, s.size());
  std::uint64_t word = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    word = word << 8 | static_cast<unsigned char>(s[i]);
    if (i % 8 == 7 || i + 1 == s.size()) {
      h = mix(h, word);
      word = 0;
    }
  }
  return h;
}

ExprGraph::ExprGraph(SymbolResolver resolver) : resolver_(std::move(resolver)) {}

std::uint64_t ExprGraph::fingerprint_of(const Node& n, const std::vector<Node>& nodes) {
  std::uint64_t h = mix(0x51ed27, static_cast<std::uint64_t>(n.op));
  h = mix(h, static_cast<std::uint64_t>(static_cast<std::int64_t>(n.payload)));
  if (n.op == Op::kNumber) h = mix(h, double_bits(n.value));
  for (int a : n.args) h = mix(h, nodes[a].fingerprint);
  return h;
}

std::size_t ExprGraph::KeyHash::operator()(const Node& n) const {
  std::uint64_t h = mix(static_cast<std::uint64_t>(n.op), static_cast<std::uint64_t>(n.payload));
  if (n.op == Op::kNumber) h = mix(h, double_bits(n.value));
  for (int a : n.args) h = mix(h, static_cast<std::uint64_t>(a));
  return static_cast<std::size_t>(h);
}

bool ExprGraph::KeyEq::operator()(const Node& a, const Node& b) const {
  if (a.op != b.op || a.payload != b.payload || a.args != b.args) return false;
  return a.op != Op::kNumber || double_bits(a.value) == double_bits(b.value);
}

bool ExprGraph::less(int a, int b) const {
  if (a == b) return false;
  const Node& x = nodes_[a];
  const Node& y = nodes_[b];
  if (x.fingerprint != y.fingerprint) return x.fingerprint < y.fingerprint;
  // A 64-bit fingerprint collision: fall back to a structural comparison.
  if (x.op != y.op) return x.op < y.op;
  if (x.payload != y.payload) return x.payload < y.payload;
  if (x.op == Op::kNumber) return double_bits(x.value) < double_bits(y.value);
  if (x.args.size() != y.args.size()) return x.args.size() < y.args.size();
  for (std::size_t i = 0; i < x.args.size(); ++i) {
    if (x.args[i] == y.args[i]) continue;
    return less(x.args[i], y.args[i]);
  }
  return false;
}

void ExprGraph::sort_args(std::vector<int>& args) const {
  std::sort(args.begin(), args.end(), [this](int a, int b) { return less(a, b); });
}

namespace {
double fold(const Node& n, const std::vector<Node>& nodes) {
  auto arg = [&](int i) { return nodes[n.args[i]].value; };
  switch (n.op) {
    case Op::kPowInt: return std::pow(arg(0), n.payload);
    case Op::kSqrt: return std::sqrt(arg(0));
    case Op::kPowReal: return std::pow(arg(0), arg(1));
    case Op::kFunc:
      switch (static_cast<Function>(n.payload)) {
        case Function::kSin: return std::sin(arg(0));
        case Function::kCos: return std::cos(arg(0));
        case Function::kTan: return std::tan(arg(0));
        case Function::kAsin: return std::asin(arg(0));
        case Function::kAcos: return std::acos(arg(0));
        case Function::kAtan: return std::atan(arg(0));
        case Function::kAtan2: return std::atan2(arg(0), arg(1));
        case Function::kExp: return std::exp(arg(0));
        case Function::kLog: return std::log(arg(0));
        case Function::kAbs: return std::fabs(arg(0));
        case Function::kSign: return arg(0) > 0 ? 1.0 : (arg(0) < 0 ? -1.0 : 0.0);
        case Function::kRamp: return arg(0) > 0 ? arg(0) : 0.0;
        case Function::kStep: return arg(0) > 0 ? 1.0 : 0.0;
      }
      break;
    default: break;
  }
  throw std::logic_error("cannot fold");
}
}  // namespace

int ExprGraph::make(Node n) {
  if (!is_commutative(n.op) && !n.args.empty()) {
    bool constant = true;
    for (int a : n.args) constant &= nodes_[a].op == Op::kNumber;
    if (constant) return number(fold(n, nodes_));
  }
  if (is_commutative(n.op)) sort_args(n.args);
  const std::uint64_t h = KeyHash{}(n);
  const int found = find_interned(n, h);
  if (found >= 0) return found;
  n.fingerprint = fingerprint_of(n, nodes_);
  const int id = static_cast<int>(nodes_.size());
  nodes_.push_back(std::move(n));
  intern(id, h);
  return id;
}

int ExprGraph::find_interned(const Node& n, std::uint64_t h) const {
  if (interned_slots_.empty()) return -1;
  const std::size_t mask = interned_slots_.size() - 1;
  for (std::size_t i = static_cast<std::size_t>(h) & mask; interned_slots_[i] >= 0; i = (i + 1) & mask)
    if (interned_hashes_[i] == h && KeyEq{}(nodes_[interned_slots_[i]], n)) return interned_slots_[i];
  if (!rewritten_keys_.empty()) {
    auto it = rewritten_keys_.find(n);
    if (it != rewritten_keys_.end()) return it->second;
  }
  return -1;
}

void ExprGraph::intern(int id, std::uint64_t h) {
  if (2 * (interned_count_ + 1) > interned_slots_.size()) {
    std::vector<int> slots = std::move(interned_slots_);
    std::vector<std::uint64_t> hashes = std::move(interned_hashes_);
    const std::size_t size = std::max<std::size_t>(64, 2 * slots.size());
    interned_slots_.assign(size, -1);
    interned_hashes_.assign(size, 0);
    for (std::size_t j = 0; j < slots.size(); ++j) {
      if (slots[j] < 0) continue;
      std::size_t i = static_cast<std::size_t>(hashes[j]) & (size - 1);
      while (interned_slots_[i] >= 0) i = (i + 1) & (size - 1);
      interned_slots_[i] = slots[j];
      interned_hashes_[i] = hashes[j];
    }
  }
  const std::size_t mask = interned_slots_.size() - 1;
  std::size_t i = static_cast<std::size_t>(h) & mask;
  for (; interned_slots_[i] >= 0; i = (i + 1) & mask)
    if (interned_hashes_[i] == h && KeyEq{}(nodes_[interned_slots_[i]], nodes_[id])) return;  // the first stays
  interned_slots_[i] = id;
  interned_hashes_[i] = h;
  ++interned_count_;
}

void ExprGraph::clear_interned() {
  interned_slots_.clear();
  interned_hashes_.clear();
  interned_count_ = 0;
  rewritten_keys_.clear();
}

int ExprGraph::number(double v) {
  if (!std::isfinite(v)) throw std::domain_error("expression contains a non-finite number");
  Node n;
  n.op = Op::kNumber;
  n.value = v == 0.0 ? 0.0 : v;
  return make(n);
}

int ExprGraph::symbol(int id) {
  Node n;
  n.op = Op::kSymbol;
  n.payload = id;
  return make(n);
}

namespace {
// Floating-point sums and products depend on the order of their operands; folding in a
// sorted order keeps the result independent of GiNaC's operand order.
double ordered_sum(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  double s = 0.0;
  for (double x : v) s += x;
  return s;
}
double ordered_product(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  double s = 1.0;
  for (double x : v) s *= x;
  return s;
}
}  // namespace

int ExprGraph::make_add(std::vector<int> args) {
  // Flatten nested sums, fold numbers, and collect like terms (c1 x + c2 x = (c1 + c2) x),
  // which appear once parameters are baked into numbers.
  std::vector<int> flat;
  std::vector<double> constants;
  for (int a : args) {
    const Node& n = nodes_[a];
    if (n.op == Op::kAdd && a >= opaque_below_) {
      for (int b : n.args) {
        if (nodes_[b].op == Op::kNumber) constants.push_back(nodes_[b].value);
        else flat.push_back(b);
      }
    } else if (n.op == Op::kNumber) {
      constants.push_back(n.value);
    } else {
      flat.push_back(a);
    }
  }
  // Like terms exist only if two terms have one magnitude (the term without its numeric
  // coefficient). Checked first by fingerprint, which needs no new node, since most sums
  // have none.
  bool like_terms = false;
  if (flat.size() >= 2) {
    std::vector<std::uint64_t> magnitudes;
    magnitudes.reserve(flat.size());
    for (int a : flat) magnitudes.push_back(split_coefficient(a).second);
    std::sort(magnitudes.begin(), magnitudes.end());
    like_terms = std::adjacent_find(magnitudes.begin(), magnitudes.end()) != magnitudes.end();
  }
  if (like_terms) {
    std::unordered_map<int, std::vector<double>> by_magnitude;
    std::vector<int> order;  // magnitudes in first-seen order; sorted canonically below
    for (int a : flat) {
      const Node& n = nodes_[a];
      int magnitude = a;
      double coeff = 1.0;
      if (n.op == Op::kMul) {
        std::vector<int> rest;
        std::vector<double> numbers;
        for (int b : n.args) {
          if (nodes_[b].op == Op::kNumber) numbers.push_back(nodes_[b].value);
          else rest.push_back(b);
        }
        if (!numbers.empty()) {
          coeff = ordered_product(numbers);
          magnitude = rest.size() == 1 ? rest[0] : make_mul(rest);
        }
      }
      auto [it, inserted] = by_magnitude.try_emplace(magnitude);
      if (inserted) order.push_back(magnitude);
      it->second.push_back(coeff);
    }
    if (order.size() != flat.size()) {
      flat.clear();
      for (int m : order) {
        const double c = ordered_sum(by_magnitude[m]);
        if (c != 0.0) flat.push_back(c == 1.0 ? m : make_mul({number(c), m}));
      }
    }
  }
  const double constant = ordered_sum(constants);
  if (constant != 0.0) flat.push_back(number(constant));
  if (flat.empty()) return number(0.0);
  if (flat.size() == 1) return flat[0];

  // Canonical sign: GiNaC writes the same sum as a - b in one process and -(b - a) in
  // another. The term whose magnitude (the term without its numeric coefficient) has the
  // smallest fingerprint must have a positive coefficient; otherwise the sum is negated
  // and returned as -1 * sum.
  std::uint64_t lead_fp = 0;
  double lead_coeff = 1.0;
  bool first = true;
  for (int a : flat) {
    auto [coeff, fp] = split_coefficient(a);
    if (first || fp < lead_fp) {
      lead_fp = fp;
      lead_coeff = coeff;
      first = false;
    }
  }
  if (lead_coeff < 0) {
    const int minus_one = number(-1.0);
    std::vector<int> negated;
    for (int a : flat) negated.push_back(make_mul({minus_one, a}));
    Node n;
    n.op = Op::kAdd;
    n.args = std::move(negated);
    return make_mul({minus_one, make(n)});
  }
  Node n;
  n.op = Op::kAdd;
  n.args = std::move(flat);
  return make(n);
}

std::pair<double, std::uint64_t> ExprGraph::split_coefficient(int id) const {
  const Node& n = nodes_[id];
  if (n.op == Op::kNumber) return {n.value, 0x1234567ULL};  // magnitude: the number 1
  if (n.op != Op::kMul) return {1.0, n.fingerprint};
  // The fingerprint of the product of the other factors, as fingerprint_of would give it,
  // mixed in place: building that product as a Node (a vector per call) was most of this
  // function's cost, and make_add calls it for every term.
  double coeff = 1.0;
  std::uint64_t h = mix(mix(0x51ed27, static_cast<std::uint64_t>(Op::kMul)), 0);
  int factors = 0, only = -1;
  for (int a : n.args) {
    if (nodes_[a].op == Op::kNumber) {
      coeff *= nodes_[a].value;
    } else {
      h = mix(h, nodes_[a].fingerprint);
      ++factors;
      only = a;
    }
  }
  if (factors == 1) return {coeff, nodes_[only].fingerprint};
  return {coeff, h};
}

int ExprGraph::make_pow_int(int base, int k) {
  if (k == 0) return number(1.0);
  if (k == 1) return base;
  const Node& b = nodes_[base];
  // (c x)^k = c^k x^k for a numeric coefficient c, so that (-s)^2 and s^2 coincide.
  if (b.op == Op::kMul) {
    double coeff = 1.0;
    std::vector<int> rest;
    for (int a : b.args) {
      if (nodes_[a].op == Op::kNumber) coeff *= nodes_[a].value;
      else rest.push_back(a);
    }
    if (coeff != 1.0) {
      int x = rest.size() == 1 ? rest[0] : make_mul(rest);
      return make_mul({number(std::pow(coeff, k)), make_pow_int(x, k)});
    }
  }
  Node n;
  n.op = Op::kPowInt;
  n.payload = k;
  n.args = {base};
  return make(n);
}

int ExprGraph::make_function(Function f, std::vector<int> args) {
  // Odd and even functions of a negated argument: f(-x) = -f(x) or f(x).
  if (args.size() == 1) {
    const Node& a = nodes_[args[0]];
    if (a.op == Op::kMul && a.args.size() == 2) {
      int num = -1, other = -1;
      for (int c : a.args) (nodes_[c].op == Op::kNumber ? num : other) = c;
      if (num >= 0 && other >= 0 && nodes_[num].value == -1.0) {
        switch (f) {
          case Function::kSin: case Function::kTan: case Function::kAsin:
          case Function::kAtan: case Function::kSign:
            return make_mul({number(-1.0), make_function(f, {other})});
          case Function::kCos: case Function::kAbs:
            return make_function(f, {other});
          default: break;
        }
      }
    }
  }
  Node n;
  n.op = Op::kFunc;
  n.payload = static_cast<int>(f);
  n.args = std::move(args);
  return make(n);
}

int ExprGraph::make_mul(std::vector<int> args) {
  std::vector<int> flat;
  std::vector<double> numbers;
  for (int a : args) {
    const Node& n = nodes_[a];
    if (n.op == Op::kMul && a >= opaque_below_) {
      for (int b : n.args) {
        if (nodes_[b].op == Op::kNumber) numbers.push_back(nodes_[b].value);
        else flat.push_back(b);
      }
    } else if (n.op == Op::kNumber) {
      numbers.push_back(n.value);
    } else {
      flat.push_back(a);
    }
  }
  const double coeff = ordered_product(numbers);
  if (coeff == 0.0) return number(0.0);
  if (coeff != 1.0) flat.push_back(number(coeff));
  if (flat.empty()) return number(1.0);
  if (flat.size() == 1) return flat[0];
  Node n;
  n.op = Op::kMul;
  n.args = std::move(flat);
  return make(n);
}

int ExprGraph::add_output(const ex& e) {
  int id = convert(e);
  outputs_.push_back(id);
  return id;
}

namespace {
enum class GinacClass { kNumeric, kSymbol, kAdd, kMul, kPower, kFunction, kConstant, kOther };

// GiNaC's class of an expression. is_a<T> is a dynamic_cast, and every failed one compares
// type names with strcmp: checked in turn for every node, that was a large part of the
// conversion. The exact classes are recognised by the address of their type_info first;
// anything else (a subclass such as realsymbol) goes through is_a.
GinacClass class_of(const ex& e) {
  const GiNaC::basic& b = ex_to<GiNaC::basic>(e);
  const std::type_info* t = &typeid(b);
  if (t == &typeid(GiNaC::mul)) return GinacClass::kMul;
  if (t == &typeid(GiNaC::add)) return GinacClass::kAdd;
  if (t == &typeid(GiNaC::power)) return GinacClass::kPower;
  if (t == &typeid(GiNaC::numeric)) return GinacClass::kNumeric;
  if (t == &typeid(GiNaC::function)) return GinacClass::kFunction;
  if (t == &typeid(GiNaC::symbol) || t == &typeid(GiNaC::realsymbol)) return GinacClass::kSymbol;
  if (is_a<numeric>(e)) return GinacClass::kNumeric;
  if (is_a<GiNaC::symbol>(e)) return GinacClass::kSymbol;
  if (is_a<GiNaC::add>(e)) return GinacClass::kAdd;
  if (is_a<GiNaC::mul>(e)) return GinacClass::kMul;
  if (is_a<GiNaC::power>(e)) return GinacClass::kPower;
  if (is_a<GiNaC::function>(e)) return GinacClass::kFunction;
  if (is_a<GiNaC::constant>(e)) return GinacClass::kConstant;
  return GinacClass::kOther;
}

// The graph's function of a GiNaC function, by serial (looked up by name once per serial).
const FunctionName* function_of(const GiNaC::function& f) {
  static std::unordered_map<unsigned, const FunctionName*> by_serial;
  auto it = by_serial.find(f.get_serial());
  if (it != by_serial.end()) return it->second;
  const std::string name = f.get_name();
  const FunctionName* found = nullptr;
  for (const auto& fn : kFunctions)
    if (name == fn.ginac) found = &fn;
  if (!found) throw std::domain_error("function '" + name + "' has no C spelling");
  by_serial.emplace(f.get_serial(), found);
  return found;
}
}  // namespace

int ExprGraph::convert(const ex& e) {
  const GiNaC::basic* key = &ex_to<GiNaC::basic>(e);
  auto it = memo_.find(key);
  if (it != memo_.end()) return it->second;
  int id = -1;
  const GinacClass c = class_of(e);
  if (c == GinacClass::kNumeric) {
    const numeric& n = ex_to<numeric>(e);
    if (!n.is_real()) throw std::domain_error("complex number in a kernel expression");
    id = number(n.to_double());
  } else if (c == GinacClass::kSymbol) {
    const ResolvedSymbol r = resolver_(e);
    id = r.baked ? number(r.value) : symbol(r.id);
  } else if (c == GinacClass::kAdd) {
    std::vector<int> args;
    for (std::size_t i = 0; i < e.nops(); ++i) args.push_back(convert(e.op(i)));
    id = make_add(std::move(args));
  } else if (c == GinacClass::kMul) {
    std::vector<int> args;
    for (std::size_t i = 0; i < e.nops(); ++i) args.push_back(convert(e.op(i)));
    id = make_mul(std::move(args));
  } else if (c == GinacClass::kPower) {
    const ex base = e.op(0);
    const ex expo = e.op(1);
    int b = convert(base);
    if (is_a<numeric>(expo) && ex_to<numeric>(expo).is_integer()) {
      id = make_pow_int(b, ex_to<numeric>(expo).to_int());
    } else if (is_a<numeric>(expo) && ex_to<numeric>(expo).is_rational() &&
               ex_to<numeric>(expo).denom() == 2) {
      // x^(k/2) = sqrt(x)^k
      Node s;
      s.op = Op::kSqrt;
      s.args = {b};
      id = make_pow_int(make(s), ex_to<numeric>(expo).numer().to_int());
    } else {
      Node n;
      n.op = Op::kPowReal;
      n.args = {b, convert(expo)};
      id = make(n);
    }
  } else if (c == GinacClass::kFunction) {
    const FunctionName* found = function_of(ex_to<GiNaC::function>(e));
    std::vector<int> args;
    for (std::size_t i = 0; i < e.nops(); ++i) args.push_back(convert(e.op(i)));
    id = make_function(found->f, std::move(args));
  } else if (c == GinacClass::kConstant) {
    id = number(ex_to<numeric>(e.evalf()).to_double());
  } else {
    throw std::domain_error("cannot generate code for expression of class " +
                            std::string(ex_to<GiNaC::basic>(e).class_name()));
  }
  memo_.emplace(key, id);
  keep_alive_.push_back(e);
  return id;
}

void ExprGraph::canonicalise() {
  std::vector<int> new_id(nodes_.size(), -1);
  std::vector<Node> out;
  out.reserve(nodes_.size());
  // Iterative post-order walk: arguments in canonical order, outputs in order.
  struct Visit {
    int id;
    std::vector<int> order;
    std::size_t next;
  };
  auto visit = [&](int id) {
    Visit v{id, nodes_[id].args, 0};
    if (is_commutative(nodes_[id].op)) sort_args(v.order);
    return v;
  };
  for (int root : outputs_) {
    if (new_id[root] >= 0) continue;
    std::vector<Visit> stack;
    stack.push_back(visit(root));
    while (!stack.empty()) {
      Visit& top = stack.back();
      if (top.next < top.order.size()) {
        int child = top.order[top.next++];
        if (new_id[child] < 0) stack.push_back(visit(child));  // invalidates `top`
        continue;
      }
      Node m;
      m.op = nodes_[top.id].op;
      m.payload = nodes_[top.id].payload;
      m.value = nodes_[top.id].value;
      m.fingerprint = nodes_[top.id].fingerprint;
      m.args = std::move(top.order);  // top is popped below
      for (int& a : m.args) a = new_id[a];
      new_id[top.id] = static_cast<int>(out.size());
      out.push_back(std::move(m));
      stack.pop_back();
    }
  }
  nodes_ = std::move(out);
  for (int& o : outputs_) o = new_id[o];
  clear_interned();
  for (std::size_t i = 0; i < nodes_.size(); ++i) intern(static_cast<int>(i), KeyHash{}(nodes_[i]));
  memo_.clear();
  keep_alive_.clear();
}

namespace {

// The pairs of extract_shared_pairs by key: an open-addressed table (linear probing, a
// power-of-two size at most half full) over a pool that never moves an entry. A pair
// whose count falls to 0 stays in the pool and counts as absent; made again, it starts
// afresh. (std::unordered_map made a node per pair and a bucket walk per look-up: a
// sixth of the whole regeneration.) A pair's first holder is kept in place, the others in
// a vector: most pairs only ever have one, and allocating for each was a cost of its own.
struct SharedPair {
  int count = 0;
  int risen_in = -1;  // the extraction in which it last joined `risen`
  int first_user = -1;
  std::vector<int> more_users;  // the nodes that held it at some time, after the first

  void add_user(int u) {
    if (first_user < 0) first_user = u;
    else more_users.push_back(u);
  }
  template <class F>
  void for_each_user(F f) const {
    if (first_user >= 0) f(first_user);
    for (int u : more_users) f(u);
  }
};

class PairTable {
 public:
  using Key = std::uint64_t;

  // The pair of `key`, or nullptr if it has none (or a count of 0).
  SharedPair* find(Key key) {
    const int i = slot_of(key);
    if (slot_pair_[i] < 0 || pool_[slot_pair_[i]].count == 0) return nullptr;
    return &pool_[slot_pair_[i]];
  }
  // The pair of `key`, made (or made afresh) with a count of 0 if it has none.
  SharedPair& operator[](Key key) {
    if (2 * (pool_.size() + 1) > slot_pair_.size()) grow();
    const int i = slot_of(key);
    if (slot_pair_[i] < 0) {
      slot_pair_[i] = static_cast<int>(pool_.size());
      pool_.emplace_back();
      keys_.push_back(key);
      return pool_.back();
    }
    SharedPair& p = pool_[slot_pair_[i]];
    if (p.count == 0) p = SharedPair{};
    return p;
  }
  template <class F>
  void for_each(F f) const {
    for (std::size_t i = 0; i < pool_.size(); ++i)
      if (pool_[i].count > 0) f(keys_[i], pool_[i]);
  }

 private:
  int slot_of(Key key) const {
    const std::size_t mask = slot_pair_.size() - 1;
    std::size_t i = static_cast<std::size_t>(mix(0x9a1c, key)) & mask;
    while (slot_pair_[i] >= 0 && keys_[slot_pair_[i]] != key) i = (i + 1) & mask;
    return static_cast<int>(i);
  }
  void grow() {
    slot_pair_.assign(std::max<std::size_t>(1024, 2 * slot_pair_.size()), -1);
    for (std::size_t p = 0; p < pool_.size(); ++p) slot_pair_[slot_of(keys_[p])] = static_cast<int>(p);
  }

  std::vector<int> slot_pair_;  // pool index per slot, -1 empty
  std::vector<SharedPair> pool_;
  std::vector<Key> keys_;  // per pool entry
};

}  // namespace

int ExprGraph::extract_shared_pairs(int max_args_considered) {
  // Pair key: (op, a, b) with a <= b, over the argument lists of sums and products, packed
  // into one integer whose order is the lexicographic order of (op, a, b).
  using Key = std::uint64_t;
  auto key_of = [](Op op, int a, int b) {
    return (static_cast<Key>(op) << 62) | (static_cast<Key>(a) << 31) | static_cast<Key>(b);
  };
  auto key_op = [](Key k) { return static_cast<Op>(k >> 62); };
  auto key_a = [](Key k) { return static_cast<int>((k >> 31) & 0x7fffffff); };
  auto key_b = [](Key k) { return static_cast<int>(k & 0x7fffffff); };
  if (nodes_.size() >= (1u << 30)) throw std::length_error("expression graph too large for pair extraction");

  // Per pair: the exact number of distinct nodes holding it, and the nodes that held it at
  // some time (checked against their current arguments when the pair is extracted).
  PairTable pairs;
  auto considered = [&](int id) {
    const Node& n = nodes_[id];
    return is_commutative(n.op) && n.args.size() >= 2 &&
           static_cast<int>(n.args.size()) <= max_args_considered;
  };
  // A factor of +-1 costs nothing once printed (it folds into a sign), so pairs with it
  // are not worth a temporary.
  auto unit_number = [&](int id) {
    const Node& n = nodes_[id];
    return n.op == Op::kNumber && (n.value == 1.0 || n.value == -1.0);
  };
  // An argument of only one sum (product) can never be in a pair that two sums (products)
  // share: arguments only leave lists (into pair nodes), so its count stays at one, unless
  // it becomes a pair node itself (an existing node that is exactly the extracted pair).
  // Its pairs are not tracked until then, which skips most pairs.
  const int original = static_cast<int>(nodes_.size());
  std::vector<char> shared_in_add(nodes_.size(), 0), shared_in_mul(nodes_.size(), 0);
  std::vector<int> sole_add(nodes_.size(), -1), sole_mul(nodes_.size(), -1);  // its one list
  {
    std::vector<int> in_add(nodes_.size(), 0), in_mul(nodes_.size(), 0);
    for (int id = 0; id < original; ++id) {
      if (!considered(id)) continue;
      const bool add = nodes_[id].op == Op::kAdd;
      for (int a : nodes_[id].args) {
        ++(add ? in_add : in_mul)[a];  // an argument twice in one list pairs with itself
        (add ? sole_add : sole_mul)[a] = id;
      }
    }
    for (int i = 0; i < original; ++i) {
      shared_in_add[i] = in_add[i] >= 2;
      shared_in_mul[i] = in_mul[i] >= 2;
    }
  }
  auto shareable = [&](Op op, int id) {
    if (id >= original) return true;  // a pair node made here
    return (op == Op::kAdd ? shared_in_add : shared_in_mul)[id] != 0;
  };
  std::vector<Key> keys;  // scratch
  std::vector<int> members;  // scratch
  // The distinct pairs of node `id` that may be shared, ascending. The arguments that may
  // pair are sorted first (a few dozen), so the pairs come out in order with repeats
  // skipped: sorting the pairs themselves (quadratic in number) was a sixth of the time.
  auto pairs_of = [&](int id) -> const std::vector<Key>& {
    keys.clear();
    members.clear();
    const Op op = nodes_[id].op;
    const bool mul = op == Op::kMul;
    for (int x : nodes_[id].args)
      if (!(mul && unit_number(x)) && shareable(op, x)) members.push_back(x);
    std::sort(members.begin(), members.end());
    const std::size_t n = members.size();
    for (std::size_t i = 0; i < n; ++i) {
      if (i > 0 && members[i] == members[i - 1]) continue;  // its pairs are the previous row's
      for (std::size_t j = i + 1; j < n; ++j) {
        if (j > i + 1 && members[j] == members[j - 1]) continue;
        keys.push_back(key_of(op, members[i], members[j]));
      }
    }
    return keys;
  };
  // Does node `u` hold the pair now?
  auto holds = [&](int u, Key k) {
    if (!considered(u) || nodes_[u].op != key_op(k)) return false;
    const auto& args = nodes_[u].args;
    const int a = key_a(k), b = key_b(k);
    if (nodes_[u].op == Op::kMul && (unit_number(a) || unit_number(b))) return false;
    const auto na = std::count(args.begin(), args.end(), a);
    if (a == b) return na >= 2;
    return na >= 1 && std::find(args.begin(), args.end(), b) != args.end();
  };

  // Max-heap on (count, then smallest key first), lazy: an entry whose count is out of date
  // is re-queued with the current count when it reaches the top. Invariant: every pair with
  // count >= 2 has an entry with at least its count, so a current top is the pair with the
  // highest count (then smallest key) of all. A count that rises is queued once per
  // extraction, with its final value (`risen`), not once per step: pushing at every step
  // filled the heap with entries that were out of date when popped (374,046 pops for 1,081
  // extractions in wheel_torus_mf's largest kernel) and was the largest single cost of
  // the whole regeneration.
  using Entry = std::pair<int, Key>;
  auto cmp = [](const Entry& x, const Entry& y) {
    if (x.first != y.first) return x.first < y.first;
    return x.second > y.second;
  };
  std::priority_queue<Entry, std::vector<Entry>, decltype(cmp)> heap(cmp);

  for (std::size_t id = 0; id < nodes_.size(); ++id) {
    if (!considered(static_cast<int>(id))) continue;
    for (Key k : pairs_of(static_cast<int>(id))) {
      SharedPair& p = pairs[k];
      ++p.count;
      p.add_user(static_cast<int>(id));
    }
  }
  pairs.for_each([&](Key k, const SharedPair& p) {
    if (p.count >= 2) heap.push({p.count, k});
  });

  int extracted = 0;
  std::vector<int> users;
  std::vector<Key> risen;  // the pairs whose count rose in this extraction
  std::vector<Key> before, after;  // a holder's pairs before and after its rewrite
  int round = 0;            // which extraction (counting the ones that found a current top)
  while (!heap.empty()) {
    // Not a structured binding: the lambda below captures key, which clang 14 (the
    // sanitizer build's compiler) does not allow for a binding.
    const int count = heap.top().first;
    const Key key = heap.top().second;
    heap.pop();
    SharedPair* top = pairs.find(key);
    if (!top) continue;
    if (top->count != count) {
      if (top->count >= 2) heap.push({top->count, key});
      continue;
    }
    risen.clear();
    ++round;
    // The current holders, ascending (stale entries and repeats dropped).
    users.clear();
    top->for_each_user([&](int u) {
      if (holds(u, key)) users.push_back(u);
    });
    std::sort(users.begin(), users.end());
    users.erase(std::unique(users.begin(), users.end()), users.end());
    top->first_user = users.empty() ? -1 : users[0];
    top->more_users.assign(users.begin() + (users.empty() ? 0 : 1), users.end());
    if (static_cast<int>(users.size()) != count)
      throw std::logic_error("extract_shared_pairs: pair count out of step with its holders");
    const Op op = key_op(key);
    const int a = key_a(key), b = key_b(key);
    // Reuse a node that is exactly this pair, else create it.
    int pair_node = -1;
    for (int u : users)
      if (nodes_[u].args.size() == 2) pair_node = u;
    if (pair_node >= 0 && pair_node < original) {
      // From now on it is an argument of several lists: track its pairs in the one list
      // that held it so far (for sums and for products).
      for (const Op list_op : {Op::kAdd, Op::kMul}) {
        if (shareable(list_op, pair_node)) continue;
        (list_op == Op::kAdd ? shared_in_add : shared_in_mul)[pair_node] = 1;
        const int p = (list_op == Op::kAdd ? sole_add : sole_mul)[pair_node];
        if (p < 0 || !considered(p) || nodes_[p].op != list_op) continue;
        const auto& pargs = nodes_[p].args;
        if (std::find(pargs.begin(), pargs.end(), pair_node) == pargs.end()) continue;
        if (list_op == Op::kMul && unit_number(pair_node)) continue;
        std::vector<int> others;
        for (int x : pargs)
          if (x != pair_node && shareable(list_op, x) && !(list_op == Op::kMul && unit_number(x))) others.push_back(x);
        std::sort(others.begin(), others.end());
        others.erase(std::unique(others.begin(), others.end()), others.end());
        for (int x : others) {
          const Key k = key_of(list_op, std::min(x, pair_node), std::max(x, pair_node));
          SharedPair& pr = pairs[k];
          ++pr.count;
          pr.add_user(p);
          if (pr.risen_in != round) {
            pr.risen_in = round;
            risen.push_back(k);
          }
        }
      }
    }
    if (pair_node < 0) {
      Node n;
      n.op = op;
      n.args = {a, b};
      pair_node = static_cast<int>(nodes_.size());
      nodes_.push_back(n);
    }
    ++extracted;
    for (int u : users) {
      if (u == pair_node) continue;
      // Rewrite u's arguments; drop the pairs it no longer holds and add the ones it now
      // holds. Only the pairs with a or b (and with the pair node) change: the two sorted
      // lists are merged, so the pairs among u's other arguments (most of them, in a long
      // sum) are not looked up at all. (Dropping all and adding all again, two table
      // look-ups per pair per holder per extraction, was most of this function's time.)
      before.clear();
      if (considered(u)) before = pairs_of(u);
      auto& args = nodes_[u].args;
      auto ia = std::find(args.begin(), args.end(), a);
      if (ia != args.end()) args.erase(ia);
      auto ib = std::find(args.begin(), args.end(), b);
      if (ib != args.end()) args.erase(ib);
      args.push_back(pair_node);
      std::sort(args.begin(), args.end());
      after.clear();
      if (considered(u)) after = pairs_of(u);
      auto drop = [&](Key k) {
        if (SharedPair* o = pairs.find(k)) --o->count;  // at 0 it counts as absent
      };
      auto add = [&](Key k) {
        SharedPair& p = pairs[k];
        ++p.count;
        p.add_user(u);
        if (p.risen_in != round) {
          p.risen_in = round;
          risen.push_back(k);
        }
      };
      std::size_t i = 0, j = 0;
      while (i < before.size() || j < after.size()) {
        if (j == after.size() || (i < before.size() && before[i] < after[j])) {
          drop(before[i++]);
        } else if (i == before.size() || after[j] < before[i]) {
          add(after[j++]);
        } else {
          ++i;
          ++j;
        }
      }
    }
    // The extracted pair's own entry was the one popped: a holder with a and b twice (a +
    // a + b + b) still holds it, so it is queued again like a risen one.
    risen.push_back(key);
    // (A pair erased and made again in this extraction may be listed twice: a repeated
    // entry in the heap is harmless, as any entry with a count out of date is.)
    for (Key k : risen) {
      const SharedPair* p = pairs.find(k);
      if (p && p->count >= 2) heap.push({p->count, k});
    }
  }
  return extracted;
}

}  // namespace bikegen::codegen

namespace bikegen::codegen {

int ExprGraph::factor_sums(std::vector<char>* rewritten_nodes) {
  if (rewritten_nodes) rewritten_nodes->assign(nodes_.size(), 0);
  // Uses of each node by parents and outputs.
  std::vector<int> uses(nodes_.size(), 0);
  for (const auto& n : nodes_)
    for (int a : n.args) ++uses[a];
  for (int o : outputs_) ++uses[o];

  int rewritten = 0;
  const std::size_t original = nodes_.size();
  for (std::size_t id = 0; id < original; ++id) {
    if (nodes_[id].op != Op::kAdd) continue;
    struct Term {
      std::vector<int> factors;  // sorted ids, numbers excluded
      double coeff;
    };
    std::vector<Term> terms;
    for (int a : nodes_[id].args) {
      const Node& t = nodes_[a];
      Term term{{}, 1.0};
      if (t.op == Op::kMul && uses[a] == 1) {
        for (int f : t.args) {
          if (nodes_[f].op == Op::kNumber) term.coeff *= nodes_[f].value;
          else term.factors.push_back(f);
        }
      } else if (t.op == Op::kNumber) {
        term.coeff = t.value;
      } else {
        term.factors.push_back(a);
      }
      std::sort(term.factors.begin(), term.factors.end());
      terms.push_back(std::move(term));
    }
    std::vector<int> common = terms[0].factors;
    for (std::size_t i = 1; i < terms.size() && !common.empty(); ++i) {
      std::vector<int> c;
      std::set_intersection(common.begin(), common.end(), terms[i].factors.begin(),
                            terms[i].factors.end(), std::back_inserter(c));
      common = std::move(c);
    }
    double scale = std::fabs(terms[0].coeff);
    for (const auto& t : terms)
      if (std::fabs(t.coeff) != scale) scale = 1.0;
    if (common.empty() && scale == 1.0) continue;
    // A term equal to the common factors alone leaves 1 (or -1) in the inner sum.
    std::vector<int> inner;
    for (const auto& t : terms) {
      std::vector<int> rest;
      std::set_difference(t.factors.begin(), t.factors.end(), common.begin(), common.end(),
                          std::back_inserter(rest));
      rest.push_back(number(t.coeff / scale));
      inner.push_back(make_mul(std::move(rest)));
    }
    int sum = make_add(std::move(inner));
    std::vector<int> outer = common;
    outer.push_back(sum);
    if (scale != 1.0) outer.push_back(number(scale));
    Node& n = nodes_[id];  // make_* may have reallocated nodes_: take the reference now
    rewritten_keys_.emplace(n, static_cast<int>(id));
    n.op = Op::kMul;
    n.args = std::move(outer);
    uses.resize(nodes_.size(), 0);
    if (rewritten_nodes) (*rewritten_nodes)[id] = 1;
    ++rewritten;
  }
  return rewritten;
}

int ExprGraph::remake(const Node& n, std::vector<int> args) {
  switch (n.op) {
    case Op::kSymbol: return symbol(n.payload);
    case Op::kNumber: return number(n.value);
    case Op::kAdd: return make_add(std::move(args));
    case Op::kMul: return make_mul(std::move(args));
    case Op::kPowInt: return make_pow_int(args[0], n.payload);
    case Op::kFunc: return make_function(static_cast<Function>(n.payload), std::move(args));
    default: {
      Node m = n;
      m.args = std::move(args);
      return make(m);
    }
  }
}

void ExprGraph::rebuild(const std::vector<char>* rewritten) {
  // Re-creates every node reachable from the outputs through the simplifying
  // constructors, children first: after in-place rewrites a sum may have cancelled to 0
  // inside a product, or two nodes may have become one. With `rewritten`, only the nodes
  // rewritten in place, those made since the marks were taken, sums of sums, products of
  // products and those above a node that came out different go through them; the others
  // were made by the constructors and would come out as they are, so they are copied (a
  // third of the optimisation's time went to remaking them).
  std::vector<Node> old = std::move(nodes_);
  nodes_.clear();
  clear_interned();
  std::vector<int> map(old.size(), -1);
  std::vector<char> changed(old.size(), 0);  // came out different from a plain copy
  for (int& root : outputs_) {
    std::vector<std::pair<int, std::size_t>> stack{{root, 0}};
    while (!stack.empty()) {
      const int id = stack.back().first;
      if (map[id] >= 0) {
        stack.pop_back();
        continue;
      }
      const std::size_t next = stack.back().second;
      if (next < old[id].args.size()) {
        ++stack.back().second;
        const int child = old[id].args[next];
        if (map[child] < 0) stack.push_back({child, 0});
        continue;
      }
      std::vector<int> args;
      // Nodes made by factor_sums itself (ids past the marks) are remade too: the
      // constructors flatten one level, and a factor rewritten in place may hold a
      // product in a product.
      const bool was_rewritten =
          rewritten == nullptr || id >= static_cast<int>(rewritten->size()) || (*rewritten)[id];
      bool copy = !was_rewritten;
      const Op op = old[id].op;
      for (int a : old[id].args) {
        args.push_back(map[a]);
        // A sum in a sum or a product in a product is flattened by the constructors
        // (make_add's sign rule can leave one: -(-s) as a term of a negated sum).
        copy = copy && !changed[a] && !(is_commutative(op) && nodes_[map[a]].op == op);
      }
      if (copy) {
        Node m = old[id];
        m.args = std::move(args);
        map[id] = make(std::move(m));
      } else {
        map[id] = remake(old[id], std::move(args));
        changed[id] = was_rewritten || nodes_[map[id]].fingerprint != old[id].fingerprint;
      }
      stack.pop_back();
    }
    root = map[root];
  }
}

int ExprGraph::distribute_sums() {
  const int original = static_cast<int>(nodes_.size());
  std::vector<int> uses(original, 0);
  for (int i = 0; i < original; ++i)
    for (int a : nodes_[i].args) ++uses[a];
  for (int o : outputs_) ++uses[o];
  int count = 0;
  // A term as (factors, coefficient): a product used once is split, anything else is one
  // factor. Factors are node ids of the new graph part (ids < original are old nodes kept).
  struct Term {
    std::vector<int> factors;  // sorted
    double coeff = 1.0;
  };
  std::function<int(std::vector<Term>)> sum_of = [&](std::vector<Term> terms) -> int {
    std::vector<int> out;
    while (!terms.empty()) {
      std::map<int, int> freq;
      for (const Term& t : terms) {
        for (std::size_t i = 0; i < t.factors.size(); ++i)
          if (i == 0 || t.factors[i] != t.factors[i - 1]) ++freq[t.factors[i]];
      }
      int best = -1, best_n = 1;
      for (const auto& [f, n] : freq)
        if (n > best_n) {
          best = f;
          best_n = n;
        }
      if (best < 0) {
        for (Term& t : terms) {
          if (t.coeff != 1.0) t.factors.push_back(number(t.coeff));
          out.push_back(make_mul(std::move(t.factors)));
        }
        break;
      }
      std::vector<Term> inner, rest;
      for (Term& t : terms) {
        auto it = std::find(t.factors.begin(), t.factors.end(), best);
        if (it == t.factors.end()) {
          rest.push_back(std::move(t));
          continue;
        }
        t.factors.erase(it);
        inner.push_back(std::move(t));
      }
      ++count;
      out.push_back(make_mul({best, sum_of(std::move(inner))}));
      terms = std::move(rest);
    }
    return make_add(std::move(out));
  };
  std::vector<int> map(original, -1);
  for (int& root : outputs_) {
    std::vector<std::pair<int, std::size_t>> stack{{root, 0}};
    while (!stack.empty()) {
      const int id = stack.back().first;
      if (map[id] >= 0) {
        stack.pop_back();
        continue;
      }
      const std::size_t next = stack.back().second;
      if (next < nodes_[id].args.size()) {
        ++stack.back().second;
        const int child = nodes_[id].args[next];
        if (map[child] < 0) stack.push_back({child, 0});
        continue;
      }
      stack.pop_back();
      const Node n = nodes_[id];  // copy: the constructors may reallocate nodes_
      if (n.op != Op::kAdd) {
        std::vector<int> args;
        bool same = true;
        for (int a : n.args) {
          args.push_back(map[a]);
          same = same && map[a] == a;
        }
        map[id] = same ? id : remake(n, std::move(args));
        continue;
      }
      std::vector<Term> terms;
      for (int a : n.args) {
        Term t;
        const int m = map[a];
        if (nodes_[a].op == Op::kMul && uses[a] == 1 && nodes_[m].op == Op::kMul) {
          for (int f : nodes_[m].args) {
            if (nodes_[f].op == Op::kNumber) t.coeff *= nodes_[f].value;
            else t.factors.push_back(f);
          }
        } else if (nodes_[m].op == Op::kNumber) {
          t.coeff = nodes_[m].value;
        } else {
          t.factors.push_back(m);
        }
        std::sort(t.factors.begin(), t.factors.end());
        terms.push_back(std::move(t));
      }
      map[id] = sum_of(std::move(terms));
    }
    root = map[root];
  }
  return count;
}

void ExprGraph::optimise(bool distribute) {
  canonicalise();
  std::vector<char> rewritten;
  factor_sums(&rewritten);
  rebuild(&rewritten);
  canonicalise();
  if (distribute) {
    // Twice, with the whole-sum factoring between: a factoring can leave a sum whose terms
    // all share a factor, and the second pass finds what that exposes (bicycle_relax
    // step_jacobians: 6,224 operations after one pass, 6,108 after two, 6,120 after three).
    for (int pass = 0; pass < 2; ++pass) {
      if (pass > 0) {
        factor_sums(&rewritten);
        rebuild(&rewritten);
        canonicalise();
      }
      distribute_sums();
      canonicalise();
    }
  }
  extract_shared_pairs();
}

}  // namespace bikegen::codegen

// ---- Differentiation on the graph ------------------------------------------------------------

namespace bikegen::codegen {

int ExprGraph::make_sqrt(int x) {
  Node s;
  s.op = Op::kSqrt;
  s.args = {x};
  return make(s);
}

int ExprGraph::function_derivative(int id) {
  // f'(x) of f(x) = node `id`; the caller multiplies by dx.
  const Node n = nodes_[id];  // copy: the constructors below may reallocate nodes_
  const int x = n.args[0];
  switch (static_cast<Function>(n.payload)) {
    case Function::kSin: return make_function(Function::kCos, {x});
    case Function::kCos: return make_mul({number(-1.0), make_function(Function::kSin, {x})});
    case Function::kTan: return make_add({number(1.0), make_pow_int(id, 2)});  // 1 + tan^2, as GiNaC
    case Function::kAsin:
      return make_pow_int(make_sqrt(make_add({number(1.0), make_mul({number(-1.0), make_pow_int(x, 2)})})), -1);
    case Function::kAcos:
      return make_mul({number(-1.0), make_pow_int(make_sqrt(make_add({number(1.0),
                                                                     make_mul({number(-1.0), make_pow_int(x, 2)})})),
                                                  -1)});
    case Function::kAtan: return make_pow_int(make_add({number(1.0), make_pow_int(x, 2)}), -1);
    case Function::kExp: return id;
    case Function::kLog: return make_pow_int(x, -1);
    // core/nonsmooth.hpp: d|x| = sign(x), d max(x, 0) = step(x), d sign = d step = 0.
    case Function::kAbs: return make_function(Function::kSign, {x});
    case Function::kRamp: return make_function(Function::kStep, {x});
    case Function::kSign:
    case Function::kStep: return number(0.0);
    case Function::kAtan2: break;
  }
  throw std::logic_error("function_derivative: atan2 has two arguments");
}

namespace {
// The base of x^(k/2), which the graph holds as sqrt(x)^k: differentiated as one power
// (d sqrt(x)^k = k/2 sqrt(x)^(k-2) dx), so that sqrt(x)^(k-1) / sqrt(x) never appears.
bool is_power_of_sqrt(const std::vector<Node>& nodes, const Node& n) {
  return n.op == Op::kPowInt && nodes[n.args[0]].op == Op::kSqrt;
}
}  // namespace

int ExprGraph::derivative(int root, int var) {
  std::vector<int>& memo = derivatives_[var];  // stable: unordered_map never moves values
  auto known = [&](int id) { return id < static_cast<int>(memo.size()) && memo[id] >= 0; };
  const int zero = number(0.0);
  std::vector<std::pair<int, std::size_t>> stack{{root, 0}};
  while (!stack.empty()) {
    const int id = stack.back().first;
    if (known(id)) {
      stack.pop_back();
      continue;
    }
    const std::size_t next = stack.back().second;
    if (next < nodes_[id].args.size()) {
      ++stack.back().second;
      const int child = nodes_[id].args[next];
      if (!known(child)) stack.push_back({child, 0});
      continue;
    }
    stack.pop_back();
    const Node n = nodes_[id];  // copy: the constructors below may reallocate nodes_
    int d = zero;
    switch (n.op) {
      case Op::kSymbol: d = n.payload == var ? number(1.0) : zero; break;
      case Op::kNumber: d = zero; break;
      case Op::kAdd: {
        std::vector<int> terms;
        for (int a : n.args)
          if (memo[a] != zero) terms.push_back(memo[a]);
        d = make_add(std::move(terms));
        break;
      }
      case Op::kMul: {
        // Product rule: sum over factors of (d factor) * (the other factors).
        std::vector<int> terms;
        for (std::size_t i = 0; i < n.args.size(); ++i) {
          if (memo[n.args[i]] == zero) continue;
          std::vector<int> f;
          for (std::size_t j = 0; j < n.args.size(); ++j)
            if (j != i) f.push_back(n.args[j]);
          f.push_back(memo[n.args[i]]);
          terms.push_back(make_mul(std::move(f)));
        }
        d = make_add(std::move(terms));
        break;
      }
      case Op::kPowInt: {
        const int b = n.args[0];
        if (memo[b] == zero) break;
        const int k = n.payload;
        if (is_power_of_sqrt(nodes_, n)) {
          const int x = nodes_[b].args[0];
          d = make_mul({number(0.5 * k), make_pow_int(b, k - 2), memo[x]});
        } else {
          d = make_mul({number(k), make_pow_int(b, k - 1), memo[b]});
        }
        break;
      }
      case Op::kSqrt: {
        const int x = n.args[0];
        if (memo[x] != zero) d = make_mul({number(0.5), make_pow_int(id, -1), memo[x]});
        break;
      }
      case Op::kPowReal: {
        const int b = n.args[0], e = n.args[1];
        std::vector<int> terms;
        if (memo[b] != zero) {
          Node p;
          p.op = Op::kPowReal;
          p.args = {b, make_add({e, number(-1.0)})};
          terms.push_back(make_mul({e, make(p), memo[b]}));
        }
        if (memo[e] != zero) terms.push_back(make_mul({id, make_function(Function::kLog, {b}), memo[e]}));
        d = make_add(std::move(terms));
        break;
      }
      case Op::kFunc: {
        if (static_cast<Function>(n.payload) == Function::kAtan2) {
          // atan2(y, x): (x dy - y dx) / (x^2 + y^2).
          const int y = n.args[0], x = n.args[1];
          std::vector<int> terms;
          if (memo[y] != zero) terms.push_back(make_mul({x, memo[y]}));
          if (memo[x] != zero) terms.push_back(make_mul({number(-1.0), y, memo[x]}));
          if (terms.empty()) break;
          d = make_mul({make_add(std::move(terms)),
                        make_pow_int(make_add({make_pow_int(x, 2), make_pow_int(y, 2)}), -1)});
          break;
        }
        const int x = n.args[0];
        if (memo[x] != zero) d = make_mul({function_derivative(id), memo[x]});
        break;
      }
    }
    if (memo.size() < nodes_.size()) memo.resize(nodes_.size(), -1);
    memo[id] = d;
  }
  return memo[root];
}

std::vector<std::pair<int, int>> ExprGraph::local_partials(int id, const std::vector<char>& dep) {
  const Node n = nodes_[id];  // copy: the constructors below may reallocate nodes_
  std::vector<std::pair<int, int>> out;
  auto add = [&](int arg, auto&& partial) {
    if (dep[arg] == 2) out.push_back({arg, partial()});
  };
  switch (n.op) {
    case Op::kSymbol:
    case Op::kNumber: break;
    case Op::kAdd:
      for (int a : n.args) add(a, [&] { return number(1.0); });
      break;
    case Op::kMul:
      for (std::size_t i = 0; i < n.args.size(); ++i)
        add(n.args[i], [&] {
          std::vector<int> others;
          for (std::size_t j = 0; j < n.args.size(); ++j)
            if (j != i) others.push_back(n.args[j]);
          return make_mul(std::move(others));
        });
      break;
    case Op::kPowInt: {
      const int b = n.args[0], k = n.payload;
      if (is_power_of_sqrt(nodes_, n))
        add(nodes_[b].args[0], [&] { return make_mul({number(0.5 * k), make_pow_int(b, k - 2)}); });
      else
        add(b, [&] { return make_mul({number(k), make_pow_int(b, k - 1)}); });
      break;
    }
    case Op::kSqrt: add(n.args[0], [&] { return make_mul({number(0.5), make_pow_int(id, -1)}); }); break;
    case Op::kPowReal: {
      const int b = n.args[0], e = n.args[1];
      add(b, [&] {
        Node p;
        p.op = Op::kPowReal;
        p.args = {b, make_add({e, number(-1.0)})};
        return make_mul({e, make(p)});
      });
      add(e, [&] { return make_mul({id, make_function(Function::kLog, {b})}); });
      break;
    }
    case Op::kFunc:
      if (static_cast<Function>(n.payload) == Function::kAtan2) {
        const int y = n.args[0], x = n.args[1];
        if (dep[x] != 2 && dep[y] != 2) break;
        const int inv = make_pow_int(make_add({make_pow_int(x, 2), make_pow_int(y, 2)}), -1);
        add(y, [&] { return make_mul({x, inv}); });
        add(x, [&] { return make_mul({number(-1.0), y, inv}); });
      } else {
        add(n.args[0], [&] { return function_derivative(id); });
      }
      break;
  }
  return out;
}

std::vector<char> ExprGraph::dependence(const std::vector<int>& roots, const std::vector<int>& vars) const {
  // 0: not reached, 1: reached and independent of vars, 2: reached and dependent.
  std::vector<char> dep(nodes_.size(), 0);
  std::set<int> var_set(vars.begin(), vars.end());
  for (int root : roots) {
    std::vector<std::pair<int, std::size_t>> stack{{root, 0}};
    while (!stack.empty()) {
      const int id = stack.back().first;
      if (dep[id]) {
        stack.pop_back();
        continue;
      }
      const std::size_t next = stack.back().second;
      const Node& n = nodes_[id];
      if (next < n.args.size()) {
        ++stack.back().second;
        if (!dep[n.args[next]]) stack.push_back({n.args[next], 0});
        continue;
      }
      stack.pop_back();
      bool d = n.op == Op::kSymbol && var_set.count(n.payload);
      for (int a : n.args) d = d || dep[a] == 2;
      dep[id] = d ? 2 : 1;
    }
  }
  return dep;
}

std::vector<int> ExprGraph::gradient(int root, const std::vector<int>& vars) {
  auto cached = gradients_.find({root, vars});
  if (cached != gradients_.end()) return cached->second;
  const int zero = number(0.0);
  const std::vector<char> dep = dependence({root}, vars);
  // Post-order of the dependent nodes: every node after all of its arguments, so that in
  // reverse every node comes after all of its users and its adjoint is complete.
  std::vector<int> order;
  {
    std::vector<char> seen(nodes_.size(), 0);
    std::vector<std::pair<int, std::size_t>> stack;
    if (dep[root] == 2) stack.push_back({root, 0});
    while (!stack.empty()) {
      const int id = stack.back().first;
      const std::size_t next = stack.back().second;
      if (next == 0 && seen[id]) {
        stack.pop_back();
        continue;
      }
      seen[id] = 1;
      if (next < nodes_[id].args.size()) {
        ++stack.back().second;
        const int child = nodes_[id].args[next];
        if (dep[child] == 2 && !seen[child]) stack.push_back({child, 0});
        continue;
      }
      order.push_back(id);
      stack.pop_back();
    }
  }
  std::unordered_map<int, std::vector<int>> contributions;
  std::unordered_map<int, int> adjoint_of_symbol;
  if (!order.empty()) contributions[root].push_back(number(1.0));
  for (auto it = order.rbegin(); it != order.rend(); ++it) {
    const int id = *it;
    auto c = contributions.find(id);
    if (c == contributions.end()) continue;
    const int adjoint = make_add(std::move(c->second));
    contributions.erase(c);
    if (adjoint == zero) continue;
    if (nodes_[id].op == Op::kSymbol) {
      adjoint_of_symbol[nodes_[id].payload] = adjoint;
      continue;
    }
    for (const auto& [arg, partial] : local_partials(id, dep)) contributions[arg].push_back(make_mul({adjoint, partial}));
  }
  std::vector<int> out;
  for (int v : vars) {
    auto a = adjoint_of_symbol.find(v);
    out.push_back(a == adjoint_of_symbol.end() ? zero : a->second);
  }
  gradients_.emplace(std::make_pair(root, vars), out);
  return out;
}

std::vector<int> ExprGraph::jacobian(const std::vector<int>& f, const std::vector<int>& vars, JacobianMode mode) {
  const std::size_t m = f.size(), n = vars.size();
  std::vector<int> out(m * n);
  if (mode == JacobianMode::kForward) {
    for (std::size_t j = 0; j < n; ++j)
      for (std::size_t i = 0; i < m; ++i) out[j * m + i] = derivative(f[i], vars[j]);
  } else if (mode == JacobianMode::kElimination) {
    return jacobian_by_elimination(f, vars);
  } else {
    for (std::size_t i = 0; i < m; ++i) {
      const std::vector<int> g = gradient(f[i], vars);
      for (std::size_t j = 0; j < n; ++j) out[j * m + i] = g[j];
    }
  }
  return out;
}

ExprGraph ExprGraph::extract(const std::vector<int>& roots) const {
  ExprGraph g(resolver_);
  std::vector<int> map(nodes_.size(), -1);
  for (int root : roots) {
    std::vector<std::pair<int, std::size_t>> stack{{root, 0}};
    while (!stack.empty()) {
      const int id = stack.back().first;
      if (map[id] >= 0) {
        stack.pop_back();
        continue;
      }
      const std::size_t next = stack.back().second;
      if (next < nodes_[id].args.size()) {
        ++stack.back().second;
        const int child = nodes_[id].args[next];
        if (map[child] < 0) stack.push_back({child, 0});
        continue;
      }
      stack.pop_back();
      Node m = nodes_[id];  // the fingerprint is structural: unchanged by renumbering
      for (int& a : m.args) a = map[a];
      map[id] = static_cast<int>(g.nodes_.size());
      g.nodes_.push_back(std::move(m));
      g.intern(map[id], KeyHash{}(g.nodes_.back()));
    }
    g.outputs_.push_back(map[root]);
  }
  return g;
}

int ExprGraph::substitute(int root, const std::unordered_map<int, int>& replace) {
  return substitute_all({root}, replace).front();
}

std::vector<int> ExprGraph::substitute_all(const std::vector<int>& roots, const std::unordered_map<int, int>& replace) {
  std::unordered_map<int, int> done;
  std::vector<int> out;
  for (int root : roots) {
  std::vector<std::pair<int, std::size_t>> stack{{root, 0}};
  while (!stack.empty()) {
    const int id = stack.back().first;
    if (done.count(id)) {
      stack.pop_back();
      continue;
    }
    auto r = replace.find(id);
    if (r != replace.end()) {
      done.emplace(id, r->second);
      stack.pop_back();
      continue;
    }
    const std::size_t next = stack.back().second;
    if (next < nodes_[id].args.size()) {
      ++stack.back().second;
      const int child = nodes_[id].args[next];
      if (!done.count(child)) stack.push_back({child, 0});
      continue;
    }
    stack.pop_back();
    const Node n = nodes_[id];  // copy: remake may reallocate nodes_
    std::vector<int> args;
    bool same = true;
    for (int a : n.args) {
      args.push_back(done.at(a));
      same = same && args.back() == a;
    }
    done.emplace(id, same ? id : remake(n, std::move(args)));
  }
  out.push_back(done.at(root));
  }
  return out;
}

namespace {

bool is_nonsmooth(const Node& n) {
  if (n.op != Op::kFunc) return false;
  const auto f = static_cast<Function>(n.payload);
  return f == Function::kAbs || f == Function::kSign || f == Function::kRamp || f == Function::kStep;
}

// A value in [0, 1) from a 64-bit key, fixed across runs.
double unit_of(std::uint64_t key) { return static_cast<double>(fingerprint_mix(0x7a65726fULL, key) >> 11) * 0x1p-53; }

}  // namespace

std::vector<int> ExprGraph::simplify_identities(const std::vector<int>& roots, int* zeroed, int* substituted) {
  constexpr int kPoints = 2;
  // In long double (64-bit mantissa): rounding leaves about 1e-17 of the magnitude after the
  // few hundred operations of an entry, so 1e-12 separates an identity from a value that is
  // small by cancellation by five orders of magnitude either way.
  using Real = long double;
  constexpr Real kZero = 1e-12L;  // relative to the magnitude (see the header)
  // The nodes below the roots in post-order, and the non-smooth functions among them.
  // (Indexed by node id, not hashed: looking positions up in a hash map for every argument
  // of every node was most of this function's time.)
  std::vector<int> order;
  std::vector<int> position(nodes_.size(), -1);    // node -> index in order, -1 not reached
  std::vector<int> free_nodes;                     // non-smooth nodes, by free-value index
  std::vector<int> free_index(nodes_.size(), -1);  // node -> its free-value index
  std::vector<std::pair<int, std::size_t>> stack;
  for (int root : roots) {
    stack.assign(1, {root, 0});
    while (!stack.empty()) {
      const int id = stack.back().first;
      if (position[id] >= 0) {
        stack.pop_back();
        continue;
      }
      const std::size_t next = stack.back().second;
      // A non-smooth function is a leaf here: its value is free, its argument unused.
      if (!is_nonsmooth(nodes_[id]) && next < nodes_[id].args.size()) {
        ++stack.back().second;
        const int child = nodes_[id].args[next];
        if (position[child] < 0) stack.push_back({child, 0});
        continue;
      }
      stack.pop_back();
      if (is_nonsmooth(nodes_[id])) {
        free_index[id] = static_cast<int>(free_nodes.size());
        free_nodes.push_back(id);
      }
      position[id] = static_cast<int>(order.size());
      order.push_back(id);
    }
  }
  const std::size_t m = free_nodes.size(), n = order.size();
  // Per point: value and magnitude of every node, and its derivatives with respect to
  // the free values (t) with their magnitudes (tm), m per node.
  struct Point {
    std::vector<Real> v, mag, t, tm;
  };
  std::vector<Point> pts(kPoints);
  for (int p = 0; p < kPoints; ++p) {
    Point& P = pts[p];
    P.v.assign(n, 0.0);
    P.mag.assign(n, 0.0);
    P.t.assign(n * m, 0.0);
    P.tm.assign(n * m, 0.0);
    std::vector<Real> prefix, suffix;
    for (std::size_t i = 0; i < n; ++i) {
      const Node& node = nodes_[order[i]];
      Real* t = P.t.data() + i * m;  // m may be 0 (no non-smooth function): no element to index
      Real* tm = P.tm.data() + i * m;
      auto at = [&](int arg) { return static_cast<std::size_t>(position[arg]); };
      Real& v = P.v[i];
      Real& mag = P.mag[i];
      if (is_nonsmooth(node)) {
        v = 0.5L + unit_of(fingerprint_mix(node.fingerprint, static_cast<std::uint64_t>(p)));
        mag = v;
        t[free_index[order[i]]] = 1.0;
        tm[free_index[order[i]]] = 1.0;
        continue;
      }
      switch (node.op) {
        case Op::kSymbol:
          v = 0.35L + 0.5L * unit_of(fingerprint_mix(static_cast<std::uint64_t>(static_cast<std::int64_t>(node.payload)),
                                                   static_cast<std::uint64_t>(p)));
          mag = v;
          break;
        case Op::kNumber:
          v = static_cast<Real>(node.value);
          mag = std::fabs(v);
          break;
        case Op::kAdd:
          for (int a : node.args) {
            const std::size_t j = at(a);
            v += P.v[j];
            mag += P.mag[j];
            for (std::size_t k = 0; k < m; ++k) {
              t[k] += P.t[j * m + k];
              tm[k] += P.tm[j * m + k];
            }
          }
          break;
        case Op::kMul: {
          // Products of the other factors, for the derivatives, by prefix and suffix.
          const std::size_t k_args = node.args.size();
          for (int pass = 0; pass < 2; ++pass) {  // 0: values, 1: magnitudes
            const std::vector<Real>& src = pass == 0 ? P.v : P.mag;
            prefix.assign(k_args + 1, 1.0);
            suffix.assign(k_args + 1, 1.0);
            for (std::size_t a = 0; a < k_args; ++a) prefix[a + 1] = prefix[a] * src[at(node.args[a])];
            for (std::size_t a = k_args; a-- > 0;) suffix[a] = suffix[a + 1] * src[at(node.args[a])];
            (pass == 0 ? v : mag) = prefix[k_args];
            Real* out = pass == 0 ? t : tm;
            const std::vector<Real>& dsrc = pass == 0 ? P.t : P.tm;
            for (std::size_t a = 0; a < k_args; ++a) {
              const Real others = prefix[a] * suffix[a + 1];
              const std::size_t j = at(node.args[a]);
              for (std::size_t k = 0; k < m; ++k) out[k] += dsrc[j * m + k] * others;
            }
          }
          break;
        }
        default: {
          // One argument through a smooth function (atan2 and real powers: two).
          Real d0 = 0.0L, d1 = 0.0L;  // partial derivatives by the arguments
          const std::size_t j0 = at(node.args[0]);
          const Real x = P.v[j0];
          if (node.op == Op::kPowInt) {
            v = std::pow(x, node.payload);
            d0 = node.payload * std::pow(x, node.payload - 1);
            // The magnitude bounds what rounding can leave of a node: an error e of the base
            // becomes |k| |x|^(k-1) e in x^k, so the base's magnitude propagates to first order
            // (not as mag^k, which for a base that cancels, |x| << mag, grew so far beyond any
            // rounding that the zero test below took 0.16 for zero: a v_cx^4 of the toroidal
            // Magic Formula wheel, whose Jacobian entries d(torque)/d(spin) were then dropped).
            mag = std::max(std::fabs(v), std::fabs(static_cast<Real>(node.payload)) *
                                             std::pow(std::fabs(x), node.payload - 1) * P.mag[j0]);
          } else if (node.op == Op::kSqrt) {
            v = std::sqrt(x);
            d0 = 0.5L / v;
          } else if (node.op == Op::kPowReal) {
            const Real e = P.v[at(node.args[1])];
            v = std::pow(x, e);
            d0 = e * std::pow(x, e - 1);
            d1 = v * std::log(x);
          } else {
            switch (static_cast<Function>(node.payload)) {
              case Function::kSin: v = std::sin(x); d0 = std::cos(x); break;
              case Function::kCos: v = std::cos(x); d0 = -std::sin(x); break;
              case Function::kTan: v = std::tan(x); d0 = 1 + v * v; break;
              case Function::kAsin: v = std::asin(x); d0 = 1 / std::sqrt(1 - x * x); break;
              case Function::kAcos: v = std::acos(x); d0 = -1 / std::sqrt(1 - x * x); break;
              case Function::kAtan: v = std::atan(x); d0 = 1 / (1 + x * x); break;
              case Function::kExp: v = std::exp(x); d0 = v; break;
              case Function::kLog: v = std::log(x); d0 = 1 / x; break;
              case Function::kAtan2: {
                const Real xx = P.v[at(node.args[1])];
                v = std::atan2(x, xx);
                d0 = xx / (x * x + xx * xx);
                d1 = -x / (x * x + xx * xx);
                break;
              }
              default: v = std::numeric_limits<Real>::quiet_NaN(); break;
            }
          }
          if (node.op != Op::kPowInt) mag = std::fabs(v);
          for (std::size_t k = 0; k < m; ++k) {
            t[k] = d0 * P.t[j0 * m + k];
            tm[k] = std::fabs(d0) * P.tm[j0 * m + k];
          }
          if (node.args.size() == 2) {
            const std::size_t j1 = at(node.args[1]);
            for (std::size_t k = 0; k < m; ++k) {
              t[k] += d1 * P.t[j1 * m + k];
              tm[k] += std::fabs(d1) * P.tm[j1 * m + k];
            }
          }
          break;
        }
      }
    }
  }

  int n_zero = 0, n_subst = 0;
  std::vector<int> out;
  out.reserve(roots.size());
  for (int root : roots) {
    const std::size_t i = static_cast<std::size_t>(position[root]);
    auto negligible = [&](Real x, Real scale) { return std::isfinite(x) && std::isfinite(scale) && std::fabs(x) <= kZero * scale; };
    bool zero = nodes_[root].op != Op::kNumber;
    for (const Point& P : pts) zero = zero && P.mag[i] > 0 && negligible(P.v[i], P.mag[i]);
    if (zero) {
      out.push_back(number(0.0));
      ++n_zero;
      continue;
    }
    std::unordered_map<int, int> replace;
    for (std::size_t k = 0; k < m; ++k) {
      bool independent = true;
      for (const Point& P : pts)
        independent = independent && P.tm[i * m + k] > 0 && negligible(P.t[i * m + k], P.tm[i * m + k]);
      if (independent) replace.emplace(free_nodes[k], number(0.0));
    }
    if (replace.empty()) {
      out.push_back(root);
      continue;
    }
    n_subst += static_cast<int>(replace.size());
    out.push_back(substitute(root, replace));
  }
  if (zeroed) *zeroed = n_zero;
  if (substituted) *substituted = n_subst;
  return out;
}

}  // namespace bikegen::codegen
