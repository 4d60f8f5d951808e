// Jacobians by vertex elimination on the linearised expression graph (cross-country
// accumulation).
//
// The linearised graph has one vertex per node that depends on the variables and one edge
// per (node, argument) pair, weighted by the local partial d node / d argument (a node of
// the graph). Every Jacobian entry d f_i / d x_j is the sum over the paths from x_j to f_i
// of the products of the edge weights. Eliminating an intermediate vertex v replaces each
// path p -> v -> s by the edge p -> s of weight w(s, v) w(v, p), added to an edge p -> s
// already there; once every intermediate vertex is gone, the edges from the variables to
// the outputs are the Jacobian. Eliminating in the order of the graph is forward mode, in
// reverse order reverse mode; any order gives the same values (the distributive law), and
// the cost of each elimination is the product of its in- and out-degrees. The order taken
// here is Markowitz's: always the vertex of smallest degree product, so that the narrow
// places of the graph (a rotation matrix that nine forces pass through, a slip angle that
// both the force and its relaxation use) are multiplied out once, where neither pure mode
// does. CSE then runs on the result as on any other Jacobian, and generate_kernels keeps
// whichever mode gives the fewest operations.
//
// Determinism: vertices are numbered in a depth-first walk of the outputs in canonical
// argument order, ties between equal degree products go to the lower number, and every
// sum is formed by make_add, which sorts its terms: the result depends on the expressions
// alone.
#include <map>
#include <queue>
#include <set>
#include <stdexcept>
#include <utility>
#include <vector>

#include "codegen/expr_graph.hpp"

namespace bikegen::codegen {

std::vector<int> ExprGraph::jacobian_by_elimination(const std::vector<int>& f, const std::vector<int>& vars) {
  const int zero = number(0.0);
  const std::vector<char> dep = dependence(f, vars);

  // Vertices: the dependent nodes, numbered in post-order (arguments first), then one
  // output vertex per f[i] (an edge of weight 1 from f[i]), so that an output that is
  // also an argument of another output is an intermediate like any other node.
  std::vector<int> node_of;          // vertex -> node (-1 for an output vertex)
  std::map<int, int> vertex_of;      // node -> vertex
  {
    std::vector<char> seen(nodes_.size(), 0);
    for (int root : f) {
      if (dep[root] != 2 || seen[root]) continue;
      std::vector<std::pair<int, std::size_t>> stack{{root, 0}};
      seen[root] = 1;
      while (!stack.empty()) {
        const int id = stack.back().first;
        const std::size_t next = stack.back().second;
        if (next < nodes_[id].args.size()) {
          ++stack.back().second;
          const int child = nodes_[id].args[next];
          if (dep[child] == 2 && !seen[child]) {
            seen[child] = 1;
            stack.push_back({child, 0});
          }
          continue;
        }
        stack.pop_back();
        vertex_of.emplace(id, static_cast<int>(node_of.size()));
        node_of.push_back(id);
      }
    }
  }
  const int inner = static_cast<int>(node_of.size());
  const int total = inner + static_cast<int>(f.size());

  // Edge weights as lists of terms, summed when first used as a factor.
  std::vector<std::map<int, std::vector<int>>> in(total);  // vertex -> (predecessor -> terms)
  std::vector<std::set<int>> out(total);                    // vertex -> successors
  auto weight = [&](int to, int from) {
    std::vector<int>& terms = in[to][from];
    if (terms.size() != 1) terms = {make_add(std::move(terms))};
    return terms[0];
  };
  for (int v = 0; v < inner; ++v) {
    const int id = node_of[v];
    if (nodes_[id].op == Op::kSymbol) continue;
    for (const auto& [arg, partial] : local_partials(id, dep)) {
      const int p = vertex_of.at(arg);
      in[v][p].push_back(partial);
      out[p].insert(v);
    }
  }
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (dep[f[i]] != 2) continue;
    const int p = vertex_of.at(f[i]), v = inner + static_cast<int>(i);
    in[v][p].push_back(number(1.0));
    out[p].insert(v);
  }

  // Markowitz order: the intermediate vertex of smallest in-degree x out-degree first
  // (a heap with stale entries skipped: a vertex is re-queued whenever its degrees change).
  auto cost = [&](int v) { return static_cast<long>(in[v].size()) * static_cast<long>(out[v].size()); };
  auto intermediate = [&](int v) { return v < inner && nodes_[node_of[v]].op != Op::kSymbol; };
  using Entry = std::pair<long, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  std::vector<char> eliminated(total, 0);
  for (int v = 0; v < inner; ++v)
    if (intermediate(v)) queue.push({cost(v), v});
  while (!queue.empty()) {
    const auto [c, v] = queue.top();
    queue.pop();
    if (eliminated[v]) continue;
    if (c != cost(v)) {  // stale: the degrees changed since; queued again at its cost now
      queue.push({cost(v), v});
      continue;
    }
    eliminated[v] = 1;
    std::vector<std::pair<int, int>> preds;  // (predecessor, weight)
    for (const auto& entry : in[v]) preds.push_back({entry.first, 0});
    for (auto& [p, w] : preds) w = weight(v, p);
    for (int s : out[v]) {
      const int w_sv = weight(s, v);
      in[s].erase(v);
      for (const auto& [p, w_vp] : preds) {
        in[s][p].push_back(make_mul({w_sv, w_vp}));
        out[p].insert(s);
      }
      if (intermediate(s)) queue.push({cost(s), s});
    }
    for (const auto& [p, w] : preds) {
      out[p].erase(v);
      if (intermediate(p)) queue.push({cost(p), p});
    }
    in[v].clear();
    out[v].clear();
  }

  for (int v = 0; v < inner; ++v)
    if (intermediate(v) && !eliminated[v]) throw std::logic_error("jacobian_by_elimination: a vertex was left");
  // Each variable's vertex (none for a variable no output depends on), found among the
  // symbol vertices rather than by symbol(), which would add a node for a missing one.
  std::vector<int> column(vars.size(), -1);
  for (int v = 0; v < inner; ++v) {
    const Node& n = nodes_[node_of[v]];
    if (n.op != Op::kSymbol) continue;
    for (std::size_t j = 0; j < vars.size(); ++j)
      if (vars[j] == n.payload) column[j] = v;
  }
  std::vector<int> jac(f.size() * vars.size(), zero);
  for (std::size_t i = 0; i < f.size(); ++i) {
    const int v = inner + static_cast<int>(i);
    for (std::size_t j = 0; j < vars.size(); ++j)
      if (column[j] >= 0 && in[v].count(column[j])) jac[j * f.size() + i] = weight(v, column[j]);
  }
  return jac;
}

int ExprGraph::import(const ExprGraph& src, int root, std::vector<int>& map, bool structural) {
  if (map.size() < src.nodes_.size()) map.resize(src.nodes_.size(), -1);
  std::vector<std::pair<int, std::size_t>> stack{{root, 0}};
  while (!stack.empty()) {
    const int id = stack.back().first;
    if (map[id] >= 0) {
      stack.pop_back();
      continue;
    }
    const Node& n = src.nodes_[id];
    const std::size_t next = stack.back().second;
    if (next < n.args.size()) {
      ++stack.back().second;
      if (map[n.args[next]] < 0) stack.push_back({n.args[next], 0});
      continue;
    }
    stack.pop_back();
    std::vector<int> args;
    args.reserve(n.args.size());
    for (int a : n.args) args.push_back(map[a]);
    if (!structural) {
      map[id] = remake(n, std::move(args));
    } else if (is_commutative(n.op) && args.size() == 1) {
      map[id] = args[0];
    } else {
      Node m;
      m.op = n.op;
      m.payload = n.payload;
      m.value = n.value;
      m.args = std::move(args);
      map[id] = make(std::move(m));
    }
  }
  return map[root];
}

std::vector<std::vector<int>> ExprGraph::jacobian_on_code(const std::vector<int>& f, const std::vector<int>& vars,
                                                          const std::vector<JacobianMode>& modes) {
  // The code list: f alone, through the optimisation every kernel gets.
  ExprGraph code = extract(f);
  code.optimise(true);
  // Made consistent again (the pair extraction rewrites argument lists in place and appends
  // pair nodes after their users), with every node of the code list opaque.
  ExprGraph lin(resolver_);
  std::vector<int> map;
  std::vector<int> roots;
  {
    // Products of more than two factors as chains of binary products, the factors that do
    // not depend on the variables first (one node: the partial of the rest by it).
    const std::vector<char> dep = code.dependence(code.outputs_, vars);
    map.assign(code.nodes_.size(), -1);
    for (int root : code.outputs_) {
      std::vector<std::pair<int, std::size_t>> stack{{root, 0}};
      while (!stack.empty()) {
        const int id = stack.back().first;
        if (map[id] >= 0) {
          stack.pop_back();
          continue;
        }
        const Node& n = code.nodes_[id];
        const std::size_t next = stack.back().second;
        if (next < n.args.size()) {
          ++stack.back().second;
          if (map[n.args[next]] < 0) stack.push_back({n.args[next], 0});
          continue;
        }
        stack.pop_back();
        if (n.op == Op::kMul && n.args.size() > 2) {
          std::vector<int> indep, depend;
          for (int a : n.args) (dep[a] == 2 ? depend : indep).push_back(map[a]);
          lin.sort_args(indep);
          lin.sort_args(depend);
          std::vector<int> chain = indep;
          chain.insert(chain.end(), depend.begin(), depend.end());
          int acc = chain[0];
          for (std::size_t i = 1; i < chain.size(); ++i) {
            Node m;
            m.op = Op::kMul;
            m.args = {acc, chain[i]};
            acc = lin.make(std::move(m));
          }
          map[id] = acc;
          continue;
        }
        map[id] = lin.import(code, id, map, true);
      }
      roots.push_back(map[root]);
    }
  }
  const int code_nodes = static_cast<int>(lin.nodes_.size());
  std::vector<std::vector<int>> out;
  std::vector<int> back;  // lin node -> node here, shared by the modes
  for (JacobianMode mode : modes) {
    lin.opaque_below_ = code_nodes;
    const std::vector<int> jac = lin.jacobian(roots, vars, mode);
    lin.opaque_below_ = 0;
    out.emplace_back();
    out.back().reserve(jac.size());
    for (int e : jac) out.back().push_back(import(lin, e, back, false));
  }
  return out;
}

}  // namespace bikegen::codegen
