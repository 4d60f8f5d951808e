#include "codegen/parameter_terms.hpp"

#include <algorithm>

namespace bikegen::codegen {

namespace {
// Term symbols between hoist and number_terms: this offset from the base plus the term's
// node in the terms graph, so that they never meet a final id.
constexpr int kProvisional = 8 << 20;

bool is_leaf(const Node& n) { return n.op == Op::kSymbol || n.op == Op::kNumber; }
bool is_minus_one(const Node& n) { return n.op == Op::kNumber && n.value == -1.0; }
}  // namespace

ParameterTerms::ParameterTerms(SymbolResolver resolver, std::function<bool(int)> is_parameter, int term_symbol_base)
    : terms_(std::move(resolver)), is_parameter_(std::move(is_parameter)), base_(term_symbol_base) {}

int ParameterTerms::import(const ExprGraph& g, int id) {
  auto it = imported_.find(id);
  if (it != imported_.end()) return it->second;
  const Node& n = g.node(id);
  int out;
  if (n.op == Op::kSymbol) {
    out = terms_.symbol(n.payload);
  } else if (n.op == Op::kNumber) {
    out = terms_.number(n.value);
  } else {
    std::vector<int> args;
    for (int a : n.args) args.push_back(import(g, a));
    out = terms_.remake(n, std::move(args));
  }
  imported_.emplace(id, out);
  return out;
}

int ParameterTerms::hoist(ExprGraph& g) {
  imported_.clear();
  const std::size_t size = g.nodes_.size();
  // Per node: depends on parameters only (numbers included), and has a parameter below it.
  std::vector<char> only(size, 0), has_parameter(size, 0), done(size, 0);
  {
    std::vector<std::pair<int, std::size_t>> stack;
    for (int root : g.outputs_) {
      stack.push_back({root, 0});
      while (!stack.empty()) {
        const int id = stack.back().first;
        if (done[id]) {
          stack.pop_back();
          continue;
        }
        const Node& n = g.nodes_[id];
        if (stack.back().second < n.args.size()) {
          const int child = n.args[stack.back().second++];
          if (!done[child]) stack.push_back({child, 0});
          continue;
        }
        stack.pop_back();
        done[id] = 1;
        if (n.op == Op::kSymbol) {
          only[id] = is_parameter_(n.payload);
          has_parameter[id] = only[id];
        } else if (n.op == Op::kNumber) {
          only[id] = 1;
        } else {
          bool p = true, any = false;
          for (int a : n.args) {
            p = p && only[a];
            any = any || has_parameter[a];
          }
          only[id] = p;
          has_parameter[id] = any;
        }
      }
    }
  }
  // A term on its own: parameter-only, with a parameter in it, neither a leaf nor the
  // negation of one.
  auto hoistable = [&](int id) {
    const Node& n = g.nodes_[id];
    if (!only[id] || !has_parameter[id] || is_leaf(n)) return false;
    if (n.op == Op::kMul && n.args.size() == 2 &&
        ((is_minus_one(g.nodes_[n.args[0]]) && is_leaf(g.nodes_[n.args[1]])) ||
         (is_minus_one(g.nodes_[n.args[1]]) && is_leaf(g.nodes_[n.args[0]]))))
      return false;
    return true;
  };
  std::unordered_map<int, int> symbol_of;  // terms_ node -> term symbol in g
  auto term_symbol = [&](int term) {
    auto it = symbol_of.find(term);
    if (it != symbol_of.end()) return it->second;
    const int s = g.symbol(base_ + kProvisional + term);
    symbol_of.emplace(term, s);
    return s;
  };
  int replaced = 0;
  auto as_used = [&](int id) {
    if (!hoistable(id)) return id;
    ++replaced;
    return term_symbol(import(g, id));
  };
  // The nodes that are not parameter-only, from the outputs: their parameter-only
  // operands become terms, grouped into one where a sum or product has several.
  std::vector<char> visited(size, 0);
  std::vector<int> stack;
  for (int& root : g.outputs_) {
    if (only[root]) {
      root = as_used(root);
      continue;
    }
    stack.push_back(root);
    while (!stack.empty()) {
      const int id = stack.back();
      stack.pop_back();
      if (visited[id]) continue;
      visited[id] = 1;
      Node n = g.nodes_[id];  // a copy: term_symbol adds nodes
      for (int a : n.args)
        if (!only[a] && !visited[a]) stack.push_back(a);
      std::vector<int> group, args;
      if (n.op == Op::kAdd || n.op == Op::kMul) {
        bool parameter = false;
        for (int a : n.args)
          if (only[a] && !(n.op == Op::kMul && is_minus_one(g.nodes_[a]))) {
            group.push_back(a);
            parameter = parameter || has_parameter[a];
          }
        if (group.size() < 2 || !parameter) group.clear();
      }
      bool changed = false;
      if (!group.empty()) {
        std::vector<int> members;
        for (int a : group) members.push_back(import(g, a));
        Node pattern;
        pattern.op = n.op;
        args.push_back(term_symbol(terms_.remake(pattern, std::move(members))));
        ++replaced;
        changed = true;
      }
      for (int a : n.args) {
        if (!group.empty() && std::find(group.begin(), group.end(), a) != group.end()) continue;
        args.push_back(as_used(a));
        changed = changed || args.back() != a;
      }
      if (changed) g.nodes_[id].args = std::move(args);
    }
  }
  return replaced;
}

std::vector<int> ParameterTerms::number_terms(const std::vector<ExprGraph*>& kernels) {
  std::unordered_map<int, int> index_of;  // terms_ node -> final index
  std::vector<int> order;
  for (ExprGraph* g : kernels) {
    std::vector<char> seen(g->nodes_.size(), 0);
    for (int root : g->outputs_) {
      std::vector<std::pair<int, std::size_t>> stack{{root, 0}};
      while (!stack.empty()) {
        const int id = stack.back().first;
        if (stack.back().second == 0) {
          if (seen[id]) {
            stack.pop_back();
            continue;
          }
          seen[id] = 1;
          Node& n = g->nodes_[id];
          if (n.op == Op::kSymbol && n.payload >= base_ + kProvisional) {
            const int term = n.payload - base_ - kProvisional;
            auto [it, inserted] = index_of.try_emplace(term, static_cast<int>(order.size()));
            if (inserted) order.push_back(term);
            n.payload = base_ + it->second;
          }
        }
        const Node& n = g->nodes_[id];
        if (stack.back().second < n.args.size()) {
          const int child = n.args[stack.back().second++];
          stack.push_back({child, 0});
          continue;
        }
        stack.pop_back();
      }
    }
  }
  return order;
}

}  // namespace bikegen::codegen
