#include "framework/io/describe.hpp"

#include <map>
#include <sstream>

#include "framework/engine/format.hpp"

namespace flotilla {

namespace {

std::string sample_time_text(const Block& b) {
  if (!b.is_discrete()) return b.continuous_state_size() > 0 ? "continuous" : "-";
  std::ostringstream out;
  out << "[" << b.sample_time()->period << ", " << b.sample_time()->offset << "]";
  return out.str();
}

}  // namespace

std::string describe(const LoadedDiagram& d) {
  const System& sys = d.system;
  std::ostringstream out;
  out << "diagram " << d.file;
  if (!d.name.empty()) out << " (" << d.name << ")";
  out << "\n  " << sys.blocks().size() << " blocks, " << sys.state_size() << " continuous states, "
      << sys.discrete_state_size() << " discrete states, " << sys.signal_size()
      << " signal values, " << sys.sample_times().size() << " sample times\n";
  if (!d.variants.empty()) {
    out << "\nvariants:\n";
    for (const auto& v : d.variants) {
      out << "  " << v.path << " = " << v.choice << "   (choices:";
      for (const auto& c : v.choices) out << " " << c;
      out << ")\n";
    }
  }
  if (!d.conditions.empty()) out << "\n" << conditions_table(d.conditions);
  out << "\nblocks:\n";
  for (const auto& sb : sys.blocks()) {
    const Block& b = *sb.block;
    out << "  " << sb.name << " : " << (sb.type.empty() ? "(C++)" : sb.type) << "   states "
        << b.continuous_state_size() << "/" << b.discrete_state_size() << "   sample "
        << sample_time_text(b) << "\n";
    for (std::size_t i = 0; i < b.input_ports().size(); ++i)
      out << "      in  " << b.input_ports()[i].name << "[" << b.input_ports()[i].width << "] <- "
          << sb.input_sources[i] << "\n";
    for (const auto& p : b.output_ports())
      out << "      out " << p.name << "[" << p.width << "]"
          << (p.direct_feedthrough() ? " (direct feedthrough)" : "") << "\n";
  }
  out << "\nexecution order:\n";
  int k = 1;
  for (const auto& step : sys.execution_order()) {
    const auto& sb = sys.blocks()[step.block];
    out << "  " << k++ << ". " << sb.name;
    if (step.port >= 0) out << "." << sb.block->output_ports()[step.port].name;
    out << "\n";
  }
  const auto& s = d.solver;
  out << "\nsolver: " << to_string(s.method) << " (linear solver " << to_string(s.linear_solver)
      << "), rtol " << s.relative_tolerance << ", atol " << s.absolute_tolerance << ", t in ["
      << s.start_time << ", " << s.final_time << "], output every " << s.output_interval << "\n";
  out << "log: " << d.log.size() << " signals\n";
  return out.str();
}

std::string to_dot(const LoadedDiagram& d) {
  const System& sys = d.system;
  std::ostringstream out;
  out << "digraph " << quoted(d.name.empty() ? d.file : d.name) << " {\n"
      << "  rankdir=LR;\n  node [shape=box, style=rounded, fontname=\"Helvetica\"];\n"
      << "  edge [fontname=\"Helvetica\", fontsize=9];\n";
  // Group blocks into nested clusters by their subsystem path.
  std::map<std::string, std::vector<int>> by_prefix;
  for (std::size_t i = 0; i < sys.blocks().size(); ++i) {
    const std::string& name = sys.blocks()[i].name;
    const auto slash = name.rfind('/');
    by_prefix[slash == std::string::npos ? "" : name.substr(0, slash)].push_back(
        static_cast<int>(i));
  }
  auto node = [&](int i, const std::string& indent) {
    const auto& sb = sys.blocks()[i];
    const auto slash = sb.name.rfind('/');
    const std::string leaf = slash == std::string::npos ? sb.name : sb.name.substr(slash + 1);
    // Two lines, the name over the type: DOT's "\n" between the quoted parts.
    const std::string name_part = quoted(leaf);
    out << indent << quoted(sb.name) << " [label="
        << name_part.substr(0, name_part.size() - 1) + "\\n" + quoted(sb.type).substr(1)
        << (sb.block->is_discrete() ? ", color=blue" : "")
        << (sb.block->continuous_state_size() > 0 ? ", penwidth=2" : "") << "];\n";
  };
  int cluster = 0;
  for (const auto& [prefix, members] : by_prefix) {
    if (prefix.empty()) {
      for (int i : members) node(i, "  ");
      continue;
    }
    out << "  subgraph cluster_" << cluster++ << " {\n    label=" << quoted(prefix)
        << ";\n    style=dashed;\n";
    for (int i : members) node(i, "    ");
    out << "  }\n";
  }
  for (const auto& sb : sys.blocks()) {
    const Block& b = *sb.block;
    for (std::size_t i = 0; i < b.input_ports().size(); ++i) {
      const std::string& source = sb.input_sources[i];
      const auto dot = source.rfind('.');
      const std::string from_block = source.substr(0, dot);
      std::string label = source.substr(dot + 1) + " -> " + b.input_ports()[i].name;
      if (b.input_ports()[i].width > 1)
        label += " [" + std::to_string(b.input_ports()[i].width) + "]";
      out << "  " << quoted(from_block) << " -> " << quoted(sb.name) << " [label=" << quoted(label)
          << "];\n";
    }
  }
  out << "}\n";
  return out.str();
}

}  // namespace flotilla
