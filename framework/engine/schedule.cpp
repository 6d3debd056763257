#include "framework/engine/schedule.hpp"

#include <algorithm>
#include <functional>
#include <queue>
#include <span>
#include <string>

#include "framework/engine/format.hpp"

namespace flotilla {

namespace {

// The scheduling nodes, numbered by entry and port, and the node that computes each
// output port: node_of(entry, port). Flat arrays: a diagram of 10^6 blocks makes a few
// allocations here, not a few per block.
struct NodeGraph {
  std::vector<ScheduleNode> nodes;
  std::vector<int> first_port;  // first_port[entry]: its outputs' place in port_node
  std::vector<int> port_node;

  int node_of(PortId id) const { return port_node[first_port[id.entry] + id.port]; }
};

NodeGraph make_nodes(const std::vector<DiagramEntry>& entries) {
  NodeGraph g;
  g.first_port.reserve(entries.size());
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const Block& b = *entries[i].block;
    const int entry = static_cast<int>(i);
    const int np = static_cast<int>(b.output_ports().size());
    g.first_port.push_back(static_cast<int>(g.port_node.size()));
    if (b.outputs_per_port() || entries[i].is_port) {
      for (int p = 0; p < np; ++p) {
        g.port_node.push_back(static_cast<int>(g.nodes.size()));
        g.nodes.push_back({entry, p});
      }
    } else {
      const int id = static_cast<int>(g.nodes.size());
      g.nodes.push_back({entry, -1});
      g.port_node.insert(g.port_node.end(), static_cast<std::size_t>(np), id);
    }
  }
  return g;
}

// An edge into a node from the node `from_node`, through one connection (the driving
// output, the input it feeds).
struct Edge {
  int from_node;
  PortId driver;
  PortId input;
};

// The edges into each node, node by node: those of node v are
// edges[begin[v], begin[v + 1]).
struct Predecessors {
  std::vector<int> begin;
  std::vector<Edge> edges;

  std::span<const Edge> of(std::size_t v) const {
    return {edges.data() + begin[v], edges.data() + begin[v + 1]};
  }
  std::size_t size() const { return begin.size() - 1; }
};

// The inputs that node `node` waits for, ascending, into `inputs`.
void awaited_inputs(const Block& b, const ScheduleNode& node, bool initialization,
                    std::vector<int>& inputs) {
  inputs.clear();
  for (int p = 0; p < static_cast<int>(b.output_ports().size()); ++p) {
    if (node.port >= 0 && p != node.port) continue;
    for (int in : b.output_ports()[p].feedthrough_inputs) inputs.push_back(in);
  }
  if (initialization && b.initial_state_from_inputs())
    for (int in = 0; in < static_cast<int>(b.input_ports().size()); ++in) inputs.push_back(in);
  std::sort(inputs.begin(), inputs.end());
  inputs.erase(std::unique(inputs.begin(), inputs.end()), inputs.end());
}

Predecessors predecessors(const std::vector<DiagramEntry>& entries, const Drivers& drivers,
                          const NodeGraph& g, bool initialization) {
  Predecessors preds;
  preds.begin.reserve(g.nodes.size() + 1);
  std::vector<int> inputs;
  for (const ScheduleNode& node : g.nodes) {
    preds.begin.push_back(static_cast<int>(preds.edges.size()));
    awaited_inputs(*entries[node.entry].block, node, initialization, inputs);
    for (int in : inputs) {
      const PortId d = drivers[node.entry][in];
      preds.edges.push_back({g.node_of(d), d, {node.entry, in}});
    }
  }
  preds.begin.push_back(static_cast<int>(preds.edges.size()));
  return preds;
}

// Kahn's algorithm, the smallest ready node first. Leaves in `indegree` the edges
// still unsatisfied: nodes with indegree > 0 are on or behind a cycle.
std::vector<int> topological_order(const Predecessors& preds, std::vector<int>& indegree) {
  const std::size_t n = preds.size();
  // The successors of each node (flat, as the predecessors): succ[succ_begin[v] ...).
  std::vector<int> succ_begin(n + 1, 0);
  for (const Edge& e : preds.edges) ++succ_begin[e.from_node + 1];
  for (std::size_t v = 0; v < n; ++v) succ_begin[v + 1] += succ_begin[v];
  std::vector<int> succ(preds.edges.size());
  std::vector<int> filled(succ_begin.begin(), succ_begin.end() - 1);
  indegree.assign(n, 0);
  for (std::size_t v = 0; v < n; ++v)
    for (const Edge& e : preds.of(v)) {
      succ[filled[e.from_node]++] = static_cast<int>(v);
      ++indegree[v];
    }
  std::priority_queue<int, std::vector<int>, std::greater<>> ready;
  for (std::size_t v = 0; v < n; ++v)
    if (indegree[v] == 0) ready.push(static_cast<int>(v));
  std::vector<int> order;
  order.reserve(n);
  while (!ready.empty()) {
    const int v = ready.top();
    ready.pop();
    order.push_back(v);
    for (int k = succ_begin[v]; k < succ_begin[v + 1]; ++k)
      if (--indegree[succ[k]] == 0) ready.push(succ[k]);
  }
  return order;
}

// One cycle among the unsorted nodes, as its edges in the direction of the signal:
// walks predecessors from the first unsorted node until a node repeats.
std::vector<Edge> find_cycle(const Predecessors& preds, const std::vector<int>& indegree) {
  std::vector<int> position(preds.size(), -1);
  int v = 0;
  while (indegree[v] == 0) ++v;
  std::vector<Edge> walk;
  std::vector<int> visited;
  while (position[v] < 0) {
    position[v] = static_cast<int>(visited.size());
    visited.push_back(v);
    for (const Edge& e : preds.of(static_cast<std::size_t>(v)))
      if (indegree[e.from_node] > 0) {
        walk.push_back(e);
        v = e.from_node;
        break;
      }
  }
  // walk[k] is the edge into visited[k]; the cycle is visited[position[v]..].
  std::vector<Edge> cycle(walk.begin() + position[v], walk.end());
  std::reverse(cycle.begin(), cycle.end());
  return cycle;
}

// "block.port" for a message: a long block name shortened (shown), the port's name after it.
std::string shown_port(const std::vector<DiagramEntry>& entries, PortId id, bool output) {
  const Block& b = *entries[id.entry].block;
  return shown(entries[id.entry].name) + "." +
         shown(output ? b.output_ports()[id.port].name : b.input_ports()[id.port].name);
}

[[noreturn]] void report_cycle(const std::vector<DiagramEntry>& entries,
                               const std::vector<Edge>& cycle, bool initialization) {
  // A cycle of 200,000 blocks is named by its first connections, then "... and N more".
  std::vector<std::string> edges;
  edges.reserve(cycle.size());
  for (const Edge& e : cycle)
    edges.push_back(shown_port(entries, e.driver, true) + " -> " +
                    shown_port(entries, e.input, false));
  std::string chain = join_or_none(edges);
  if (cycle.size() > 1) chain += " (" + std::to_string(cycle.size()) + " connections)";
  if (initialization)
    throw DiagramError(
        "initialisation loop: " + chain +
        " (a block that takes its initial state from its input depends, at t0, on itself)");
  throw DiagramError("algebraic loop: " + chain +
                     " (every block on this cycle feeds its input directly through to its "
                     "output; break it with a block that has state, e.g. UnitDelay, "
                     "Integrator or FirstOrderFilter)");
}

std::vector<ScheduleNode> sort_nodes(const std::vector<DiagramEntry>& entries,
                                     const Drivers& drivers, const NodeGraph& g,
                                     bool initialization) {
  const auto preds = predecessors(entries, drivers, g, initialization);
  std::vector<int> indegree;
  const std::vector<int> order = topological_order(preds, indegree);
  if (order.size() != g.nodes.size())
    report_cycle(entries, find_cycle(preds, indegree), initialization);
  std::vector<ScheduleNode> out;
  out.reserve(order.size());
  for (int v : order) out.push_back(g.nodes[v]);
  return out;
}

}  // namespace

Schedule schedule(const std::vector<DiagramEntry>& entries, const Drivers& drivers) {
  const NodeGraph g = make_nodes(entries);
  Schedule s;
  s.execution_order = sort_nodes(entries, drivers, g, false);
  s.initialization_order = sort_nodes(entries, drivers, g, true);
  return s;
}

}  // namespace flotilla
