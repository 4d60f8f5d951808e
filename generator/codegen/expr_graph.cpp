#include "codegen/expr_graph.hpp"

#include "core/nonsmooth.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <queue>
#include <set>
#include <stdexcept>
#include <tuple>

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
  auto it = interned_.find(n);
  if (it != interned_.end()) return it->second;
  n.fingerprint = fingerprint_of(n, nodes_);
  int id = static_cast<int>(nodes_.size());
  nodes_.push_back(n);
  interned_.emplace(nodes_.back(), id);
  return id;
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
    if (n.op == Op::kAdd) {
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
  {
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
  double coeff = 1.0;
  Node rest;
  rest.op = Op::kMul;
  for (int a : n.args) {
    if (nodes_[a].op == Op::kNumber) coeff *= nodes_[a].value;
    else rest.args.push_back(a);
  }
  if (rest.args.size() == 1) return {coeff, nodes_[rest.args[0]].fingerprint};
  return {coeff, fingerprint_of(rest, nodes_)};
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
    if (n.op == Op::kMul) {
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

int ExprGraph::convert(const ex& e) {
  const GiNaC::basic* key = &ex_to<GiNaC::basic>(e);
  auto it = memo_.find(key);
  if (it != memo_.end()) return it->second;
  int id = -1;
  if (is_a<numeric>(e)) {
    const numeric& n = ex_to<numeric>(e);
    if (!n.is_real()) throw std::domain_error("complex number in a kernel expression");
    id = number(n.to_double());
  } else if (is_a<GiNaC::symbol>(e)) {
    const ResolvedSymbol r = resolver_(e);
    id = r.baked ? number(r.value) : symbol(r.id);
  } else if (is_a<GiNaC::add>(e)) {
    std::vector<int> args;
    for (std::size_t i = 0; i < e.nops(); ++i) args.push_back(convert(e.op(i)));
    id = make_add(std::move(args));
  } else if (is_a<GiNaC::mul>(e)) {
    std::vector<int> args;
    for (std::size_t i = 0; i < e.nops(); ++i) args.push_back(convert(e.op(i)));
    id = make_mul(std::move(args));
  } else if (is_a<GiNaC::power>(e)) {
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
  } else if (is_a<GiNaC::function>(e)) {
    const std::string name = ex_to<GiNaC::function>(e).get_name();
    const FunctionName* found = nullptr;
    for (const auto& f : kFunctions)
      if (name == f.ginac) found = &f;
    if (!found) throw std::domain_error("function '" + name + "' has no C spelling");
    std::vector<int> args;
    for (std::size_t i = 0; i < e.nops(); ++i) args.push_back(convert(e.op(i)));
    id = make_function(found->f, std::move(args));
  } else if (is_a<GiNaC::constant>(e)) {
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
      Node m = nodes_[top.id];
      m.args = top.order;
      for (int& a : m.args) a = new_id[a];
      new_id[top.id] = static_cast<int>(out.size());
      out.push_back(std::move(m));
      stack.pop_back();
    }
  }
  nodes_ = std::move(out);
  for (int& o : outputs_) o = new_id[o];
  interned_.clear();
  for (std::size_t i = 0; i < nodes_.size(); ++i) interned_.emplace(nodes_[i], static_cast<int>(i));
  memo_.clear();
  keep_alive_.clear();
}

int ExprGraph::extract_shared_pairs(int max_args_considered) {
  // Pair key: (op, a, b) with a <= b, over the argument lists of sums and products.
  using Key = std::tuple<int, int, int>;
  std::map<Key, std::set<int>> occurrences;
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
  auto for_pairs = [&](int id, auto&& fn) {
    const auto& a = nodes_[id].args;
    const bool mul = nodes_[id].op == Op::kMul;
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (mul && unit_number(a[i])) continue;
      for (std::size_t j = i + 1; j < a.size(); ++j) {
        if (mul && unit_number(a[j])) continue;
        fn(Key{static_cast<int>(nodes_[id].op), std::min(a[i], a[j]), std::max(a[i], a[j])});
      }
    }
  };
  for (std::size_t id = 0; id < nodes_.size(); ++id)
    if (considered(static_cast<int>(id)))
      for_pairs(static_cast<int>(id), [&](const Key& k) { occurrences[k].insert(static_cast<int>(id)); });

  // Max-heap on (count, then smallest key first).
  using Entry = std::pair<std::size_t, Key>;
  auto cmp = [](const Entry& x, const Entry& y) {
    if (x.first != y.first) return x.first < y.first;
    return x.second > y.second;
  };
  std::priority_queue<Entry, std::vector<Entry>, decltype(cmp)> heap(cmp);
  for (const auto& [k, s] : occurrences)
    if (s.size() >= 2) heap.push({s.size(), k});

  int extracted = 0;
  while (!heap.empty()) {
    auto [count, key] = heap.top();
    heap.pop();
    auto it = occurrences.find(key);
    if (it == occurrences.end()) continue;
    if (it->second.size() != count) {
      if (it->second.size() >= 2) heap.push({it->second.size(), key});
      continue;
    }
    const auto [op, a, b] = key;
    std::vector<int> users(it->second.begin(), it->second.end());
    // Reuse a node that is exactly this pair, else create it.
    int pair_node = -1;
    for (int u : users)
      if (nodes_[u].args.size() == 2) pair_node = u;
    if (pair_node < 0) {
      Node n;
      n.op = static_cast<Op>(op);
      n.args = {a, b};
      pair_node = static_cast<int>(nodes_.size());
      nodes_.push_back(n);
    }
    ++extracted;
    for (int u : users) {
      if (u == pair_node) continue;
      // Drop u's pairs, rewrite its arguments, add its new pairs.
      if (considered(u))
        for_pairs(u, [&](const Key& k) {
          auto o = occurrences.find(k);
          if (o != occurrences.end()) {
            o->second.erase(u);
            if (o->second.empty()) occurrences.erase(o);
          }
        });
      auto& args = nodes_[u].args;
      auto ia = std::find(args.begin(), args.end(), a);
      if (ia != args.end()) args.erase(ia);
      auto ib = std::find(args.begin(), args.end(), b);
      if (ib != args.end()) args.erase(ib);
      args.push_back(pair_node);
      std::sort(args.begin(), args.end());
      if (considered(u))
        for_pairs(u, [&](const Key& k) {
          auto& s = occurrences[k];
          s.insert(u);
          if (s.size() >= 2) heap.push({s.size(), k});
        });
    }
  }
  return extracted;
}

}  // namespace bikegen::codegen

namespace bikegen::codegen {

int ExprGraph::factor_sums() {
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
    n.op = Op::kMul;
    n.args = std::move(outer);
    uses.resize(nodes_.size(), 0);
    ++rewritten;
  }
  return rewritten;
}

void ExprGraph::rebuild() {
  // Re-creates every node reachable from the outputs through the simplifying
  // constructors, children first: after in-place rewrites a sum may have cancelled to 0
  // inside a product, or two nodes may have become one.
  std::vector<Node> old = std::move(nodes_);
  nodes_.clear();
  interned_.clear();
  std::vector<int> map(old.size(), -1);
  auto remake = [&](const Node& n, std::vector<int> args) {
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
  };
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
      for (int a : old[id].args) args.push_back(map[a]);
      map[id] = remake(old[id], std::move(args));
      stack.pop_back();
    }
    root = map[root];
  }
}

void ExprGraph::optimise() {
  canonicalise();
  factor_sums();
  rebuild();
  canonicalise();
  extract_shared_pairs();
}

}  // namespace bikegen::codegen
