#include "framework/engine/diagram_builder.hpp"

#include <algorithm>
#include <cstdint>
#include <functional>
#include <queue>
#include <unordered_map>

#include "framework/engine/error.hpp"
#include "framework/engine/format.hpp"

namespace flotilla {

namespace {

// A subsystem port: a pass-through that the build removes.
class PortBlock final : public Block {
 public:
  explicit PortBlock(int width) {
    declare_input("u", width);
    declare_output("y", width, true);
  }
  void outputs(const Context& ctx) const override { ctx.output(0) = ctx.input(0); }
};

// An error at `origin` (where the block or connection was declared), if it is known.
DiagramError located(const SourceLocation& origin, const std::string& message) {
  return origin.empty() ? DiagramError(message) : DiagramError(origin, message);
}

template <class Ports>
std::vector<std::string> names_of(const Ports& ports) {
  std::vector<std::string> out;
  for (const auto& p : ports) out.push_back(p.name);
  return out;
}

struct PortId {
  int entry = -1;
  int port = -1;
};

}  // namespace

Block& DiagramBuilder::add(const std::string& name, std::unique_ptr<Block> block,
                           SourceLocation origin, std::string type) {
  if (name.empty() || name.find('.') != std::string::npos)
    throw DiagramError(
        located(origin, "block name '" + name + "' must be non-empty and contain no '.'"));
  const auto [existing, inserted] = entry_index_.emplace(name, static_cast<int>(entries_.size()));
  if (!inserted)
    throw DiagramError(located(origin, "duplicate block name '" + name + "' (first declared at " +
                                           entries_[existing->second].origin.text() + ")"));
  entries_.push_back({name, std::move(origin), std::move(block), std::move(type), false, ""});
  return *entries_.back().block;
}

void DiagramBuilder::add_port(const std::string& name, int width, std::string description,
                              SourceLocation origin) {
  if (width < 1)
    throw DiagramError(
        located(origin, description + ": width must be >= 1, got " + std::to_string(width)));
  add(name, std::make_unique<PortBlock>(width), std::move(origin));
  entries_.back().is_port = true;
  entries_.back().description = std::move(description);
}

bool DiagramBuilder::has(const std::string& name) const {
  return entry_index_.count(name) > 0;
}

void DiagramBuilder::connect(const std::string& from, const std::string& to,
                             SourceLocation origin) {
  connections_.push_back({from, to, std::move(origin)});
}

System DiagramBuilder::build() && {
  const int n = static_cast<int>(entries_.size());
  std::unordered_map<std::string, int> index;
  for (int i = 0; i < n; ++i) index.emplace(entries_[i].name, i);

  // Port names by entry, kept apart from the blocks (which move into the System).
  std::vector<std::vector<std::string>> input_names, output_names;
  for (const auto& e : entries_) {
    input_names.push_back(names_of(e.block->input_ports()));
    output_names.push_back(names_of(e.block->output_ports()));
  }
  auto label = [&](PortId id, bool output) {
    return entries_[id.entry].name + "." +
           (output ? output_names[id.entry][id.port] : input_names[id.entry][id.port]);
  };

  // Resolves "block.port" (or "block") to a port of the given direction.
  auto resolve = [&](const std::string& ref, bool output, const SourceLocation& origin) -> PortId {
    const auto dot = ref.rfind('.');
    const std::string block_name = dot == std::string::npos ? ref : ref.substr(0, dot);
    auto it = index.find(block_name);
    if (it == index.end())
      throw DiagramError(located(origin, "unknown block '" + block_name + "' in '" + ref + "'"));
    const Block& b = *entries_[it->second].block;
    const auto outs = names_of(b.output_ports());
    const auto ins = names_of(b.input_ports());
    const auto& wanted = output ? outs : ins;
    const auto& other = output ? ins : outs;
    const char* role = output ? "output" : "input";
    if (dot == std::string::npos) {
      if (wanted.size() == 1) return {it->second, 0};
      throw DiagramError(located(origin, "'" + ref + "' must name one " + role +
                                             " port of block '" + block_name + "' as '" +
                                             block_name + ".port' (its " + role +
                                             "s: " + join_or_none(wanted) + ")"));
    }
    const std::string port = ref.substr(dot + 1);
    for (std::size_t k = 0; k < wanted.size(); ++k)
      if (wanted[k] == port) return {it->second, static_cast<int>(k)};
    if (std::find(other.begin(), other.end(), port) != other.end())
      throw DiagramError(located(
          origin, "'" + ref + "' is an " + (output ? "input" : "output") + ", but a connection " +
                      (output ? "starts at an output" : "ends at an input") + " (" + role +
                      "s of '" + block_name + "': " + join_or_none(wanted) + ")"));
    throw DiagramError(located(origin, "block '" + block_name + "' has no " + role + " port '" +
                                           port + "' (its " + role + "s: " + join_or_none(wanted) +
                                           ")"));
  };

  // driver[entry][input] = the output port that feeds it.
  std::vector<std::vector<PortId>> driver(static_cast<std::size_t>(n));
  std::vector<std::vector<SourceLocation>> driver_origin(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    driver[i].assign(entries_[i].block->input_ports().size(), PortId{});
    driver_origin[i].assign(entries_[i].block->input_ports().size(), SourceLocation{});
  }
  for (const auto& c : connections_) {
    const PortId src = resolve(c.from, true, c.origin);
    const PortId dst = resolve(c.to, false, c.origin);
    const int w_src = entries_[src.entry].block->output_ports()[src.port].width;
    const int w_dst = entries_[dst.entry].block->input_ports()[dst.port].width;
    if (w_src != w_dst)
      throw DiagramError(located(c.origin, "width mismatch: " + label(src, true) + " has width " +
                                               std::to_string(w_src) + " but " + label(dst, false) +
                                               " expects " + std::to_string(w_dst)));
    PortId& slot = driver[dst.entry][dst.port];
    if (slot.entry >= 0)
      throw DiagramError(located(c.origin, "input " + label(dst, false) +
                                               " is connected twice: from " + label(slot, true) +
                                               " (" + driver_origin[dst.entry][dst.port].text() +
                                               ") and from " + label(src, true)));
    slot = src;
    driver_origin[dst.entry][dst.port] = c.origin;
  }
  for (int i = 0; i < n; ++i)
    for (std::size_t k = 0; k < driver[i].size(); ++k)
      if (driver[i][k].entry < 0) {
        const Entry& e = entries_[i];
        if (e.is_port) throw DiagramError(located(e.origin, e.description + " is not connected"));
        throw DiagramError(located(
            e.origin, "input " + label({i, static_cast<int>(k)}, false) + " is not connected"));
      }

  // Scheduling nodes: one per output port for ports and per-port blocks, one per
  // block otherwise (its outputs computed together). Blocks without outputs get a node too.
  struct Node {
    int entry;
    int port;  // -1: all outputs
  };
  std::vector<Node> nodes;
  std::vector<std::vector<int>> node_of(static_cast<std::size_t>(n));  // [entry][port] -> node
  for (int i = 0; i < n; ++i) {
    const Block& b = *entries_[i].block;
    const int np = static_cast<int>(b.output_ports().size());
    node_of[i].assign(static_cast<std::size_t>(np), -1);
    if (b.outputs_per_port() || entries_[i].is_port) {
      for (int p = 0; p < np; ++p) {
        node_of[i][p] = static_cast<int>(nodes.size());
        nodes.push_back({i, p});
      }
    } else {
      const int id = static_cast<int>(nodes.size());
      nodes.push_back({i, -1});
      for (int p = 0; p < np; ++p) node_of[i][p] = id;
    }
  }

  // Edges: predecessor node -> node, remembering the connection (driver output, input).
  struct Edge {
    int from_node;
    PortId driver;
    PortId input;
  };
  auto make_edges = [&](bool initialization) {
    std::vector<std::vector<Edge>> preds(nodes.size());
    for (std::size_t v = 0; v < nodes.size(); ++v) {
      const Node& node = nodes[v];
      const Block& b = *entries_[node.entry].block;
      std::vector<int> inputs;
      const bool all_inputs = initialization && b.initial_state_from_inputs();
      for (int p = 0; p < static_cast<int>(b.output_ports().size()); ++p) {
        if (node.port >= 0 && p != node.port) continue;
        for (int in : b.output_ports()[p].feedthrough_inputs) inputs.push_back(in);
      }
      if (all_inputs)
        for (int in = 0; in < static_cast<int>(b.input_ports().size()); ++in) inputs.push_back(in);
      std::sort(inputs.begin(), inputs.end());
      inputs.erase(std::unique(inputs.begin(), inputs.end()), inputs.end());
      for (int in : inputs) {
        const PortId d = driver[node.entry][in];
        preds[v].push_back({node_of[d.entry][d.port], d, {node.entry, in}});
      }
    }
    return preds;
  };

  auto sort_nodes = [&](bool initialization) {
    const auto preds = make_edges(initialization);
    std::vector<std::vector<int>> succs(nodes.size());
    std::vector<int> indegree(nodes.size(), 0);
    for (std::size_t v = 0; v < nodes.size(); ++v)
      for (const Edge& e : preds[v]) {
        succs[e.from_node].push_back(static_cast<int>(v));
        ++indegree[v];
      }
    std::priority_queue<int, std::vector<int>, std::greater<>> ready;
    for (std::size_t v = 0; v < nodes.size(); ++v)
      if (indegree[v] == 0) ready.push(static_cast<int>(v));
    std::vector<int> order;
    while (!ready.empty()) {
      const int v = ready.top();
      ready.pop();
      order.push_back(v);
      for (int w : succs[v])
        if (--indegree[w] == 0) ready.push(w);
    }
    if (order.size() == nodes.size()) return order;

    // A cycle remains: walk predecessors among unsorted nodes until one repeats.
    std::vector<int> position(nodes.size(), -1);
    int v = 0;
    while (indegree[v] == 0) ++v;
    std::vector<Edge> walk;
    std::vector<int> visited;
    while (position[v] < 0) {
      position[v] = static_cast<int>(visited.size());
      visited.push_back(v);
      for (const Edge& e : preds[v])
        if (indegree[e.from_node] > 0) {
          walk.push_back(e);
          v = e.from_node;
          break;
        }
    }
    // walk[k] is the edge into visited[k]; the cycle is visited[position[v]..].
    std::vector<Edge> cycle(walk.begin() + position[v], walk.end());
    std::reverse(cycle.begin(), cycle.end());
    std::string chain;
    for (const Edge& e : cycle)
      chain += (chain.empty() ? "" : ", ") + label(e.driver, true) + " -> " + label(e.input, false);
    if (initialization)
      throw DiagramError(
          "initialisation loop: " + chain +
          " (a block that takes its initial state from its input depends, at t0, on itself)");
    throw DiagramError("algebraic loop: " + chain +
                       " (every block on this cycle feeds its input directly through to its "
                       "output; break it with a block that has state, e.g. UnitDelay, "
                       "Integrator or FirstOrderFilter)");
  };

  const std::vector<int> order = sort_nodes(false);
  const std::vector<int> init_order = sort_nodes(true);

  // Follows subsystem ports through to the leaf output that drives them.
  std::function<PortId(PortId)> leaf_driver = [&](PortId id) -> PortId {
    if (!entries_[id.entry].is_port) return id;
    return leaf_driver(driver[id.entry][0]);
  };

  // The buffers are laid out with int offsets: refuse sizes that would overflow them or
  // exhaust memory (2^27 doubles, 1 GiB, per buffer), before allocating anything.
  constexpr std::int64_t kMaxValues = std::int64_t{1} << 27;
  std::int64_t signal_values = 0, state_values = 0;
  for (const auto& e : entries_) {
    if (e.is_port) continue;
    for (const auto& p : e.block->output_ports()) signal_values += p.width;
    state_values += e.block->continuous_state_size() + e.block->discrete_state_size();
  }
  if (signal_values > kMaxValues || state_values > kMaxValues)
    throw DiagramError("the diagram needs " + std::to_string(signal_values) +
                       " signal values and " + std::to_string(state_values) + " states; at most " +
                       std::to_string(kMaxValues) + " of each fit in memory");
  System system;
  std::vector<int> system_index(static_cast<std::size_t>(n), -1);
  for (int i = 0; i < n; ++i) {
    if (entries_[i].is_port) continue;
    Entry& e = entries_[i];
    system_index[i] = static_cast<int>(system.blocks_.size());
    SystemBlock sb;
    sb.name = e.name;
    sb.origin = e.origin.text();
    sb.type = e.type;
    sb.state_offset = system.state_size_;
    sb.discrete_offset = system.discrete_size_;
    system.state_size_ += e.block->continuous_state_size();
    system.discrete_size_ += e.block->discrete_state_size();
    for (const auto& p : e.block->output_ports()) {
      sb.output_offsets.push_back(system.signal_size_);
      system.signal_size_ += p.width;
    }
    if (const auto& st = e.block->sample_time()) {
      auto it = std::find(system.sample_times_.begin(), system.sample_times_.end(), *st);
      sb.sample_time_index = static_cast<int>(it - system.sample_times_.begin());
      if (it == system.sample_times_.end()) system.sample_times_.push_back(*st);
    }
    sb.block = std::move(e.block);
    system.block_index_.emplace(sb.name, system_index[i]);
    system.blocks_.push_back(std::move(sb));
  }
  auto offset_of = [&](PortId leaf) {
    return system.blocks_[system_index[leaf.entry]].output_offsets[leaf.port];
  };
  for (int i = 0; i < n; ++i) {
    if (entries_[i].is_port) continue;
    SystemBlock& sb = system.blocks_[system_index[i]];
    for (const PortId& d : driver[i]) {
      const PortId leaf = leaf_driver(d);
      sb.input_offsets.push_back(offset_of(leaf));
      sb.input_sources.push_back(label(leaf, true));
    }
  }
  // Signal names: every leaf output, and every subsystem port by its own name.
  for (int i = 0; i < n; ++i) {
    const Block& b =
        entries_[i].is_port ? *entries_[i].block : *system.blocks_[system_index[i]].block;
    for (int p = 0; p < static_cast<int>(b.output_ports().size()); ++p) {
      const PortId leaf = leaf_driver({i, p});
      system.signal_names_[entries_[i].name + "." + b.output_ports()[p].name] = {
          offset_of(leaf), b.output_ports()[p].width};
    }
  }
  auto to_steps = [&](const std::vector<int>& node_order) {
    std::vector<OutputStep> steps;
    for (int v : node_order) {
      const Node& node = nodes[v];
      if (entries_[node.entry].is_port) continue;
      steps.push_back({system_index[node.entry], node.port});
    }
    return steps;
  };
  system.order_ = to_steps(order);
  system.init_order_ = to_steps(init_order);
  return system;
}

}  // namespace flotilla
