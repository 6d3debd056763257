// The diagram part of a report: every block with its type, ports, parameters as written and
// logged columns, the conditions, and the drawing (Graphviz's `dot -Tsvg` of to_dot's graph,
// subsystems as clusters).
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "framework/engine/log_columns.hpp"
#include "framework/engine/user_files.hpp"
#include "framework/io/describe.hpp"
#include "framework/io/json_loader.hpp"
#include "framework/io/run_output.hpp"
#include "framework/studies/figures.hpp"
#include "framework/studies/report.hpp"

namespace flotilla {
namespace {

namespace fs = std::filesystem;

// The block's entry as its file writes it ("diagrams/a.json: /blocks/3"), or null when the
// origin names no readable JSON value.
class WrittenBlocks {
 public:
  Json params_at(const std::string& origin) {
    const auto colon = origin.rfind(": /");
    if (colon == std::string::npos) return nullptr;
    const std::string file = origin.substr(0, colon);
    auto [it, inserted] = files_.try_emplace(file);
    if (inserted) {
      try {
        it->second = parse_json_text(read_regular_file(file, "diagram"), file);
      } catch (const Error&) {
        it->second = nullptr;  // shown as "not readable"; the diagram itself loaded
      }
    }
    if (it->second.is_null()) return nullptr;
    try {
      const Json& entry = it->second.at(Json::json_pointer(origin.substr(colon + 2)));
      if (entry.is_object() && entry.contains("params")) return entry["params"];
      return Json::object();
    } catch (const Json::exception&) {
      return nullptr;
    }
  }

 private:
  std::map<std::string, Json> files_;
};

// The SVG that `dot -Tsvg` draws of `dot_text`, from its <svg> element on. Graphviz runs
// beside the report (DIR/.report-graph.dot), which is removed after.
std::string draw_svg(const std::string& dot_text, const fs::path& scratch_dir) {
  const fs::path dot_file = scratch_dir / ".report-graph.dot";
  const fs::path svg_file = scratch_dir / ".report-graph.svg";
  const fs::path log_file = scratch_dir / ".report-graph.log";
  write_file(dot_file.string(), dot_text);
  const std::string command = "dot -Tsvg " + shell_word(dot_file.string()) + " -o " +
                              shell_word(svg_file.string()) + " > " +
                              shell_word(log_file.string()) + " 2>&1";
  const int status = std::system(command.c_str());
  std::string svg;
  if (status == 0 && fs::exists(svg_file)) svg = read_regular_file(svg_file.string(), "drawing");
  std::string log;
  if (fs::exists(log_file)) log = read_regular_file(log_file.string(), "Graphviz's output");
  std::error_code ignored;
  for (const auto& f : {dot_file, svg_file, log_file}) fs::remove(f, ignored);
  const auto start = svg.find("<svg");
  if (status != 0 || start == std::string::npos)
    throw Error(
        "report: Graphviz's dot could not draw the diagram (is graphviz installed? "
        "scripts/setup.sh installs it)" +
        (log.empty() ? std::string() : ": " + log.substr(0, 500)));
  return svg.substr(start);
}

Json ports_of(const SystemBlock& sb) {
  Json inputs = Json::array();
  for (std::size_t i = 0; i < sb.block->input_ports().size(); ++i)
    inputs.push_back({{"name", sb.block->input_ports()[i].name},
                      {"width", sb.block->input_ports()[i].width},
                      {"source", sb.input_sources[i]}});
  Json outputs = Json::array();
  for (const auto& p : sb.block->output_ports())
    outputs.push_back({{"name", p.name}, {"width", p.width}});
  return {{"inputs", inputs}, {"outputs", outputs}};
}

Json conditions_of(const std::vector<ConditionResult>& conditions) {
  Json out = Json::array();
  for (const auto& c : conditions)
    out.push_back({{"name", c.name},
                   {"expression", c.expression},
                   {"must_be", c.must_be},
                   {"value", c.value},
                   {"holds", c.holds},
                   {"source", c.source},
                   {"comment", c.comment}});
  return out;
}

}  // namespace

Json report_diagram(const std::string& file, const LoadOptions& options,
                    std::size_t max_drawn_blocks, const std::string& scratch_dir) {
  const LoadedDiagram diagram = load_diagram(file, options);
  // The CSV's columns as the run names them (a vector signal logged whole gives name[0],
  // name[1], ...), each with the output port the log names ("block.port", a subsystem's
  // port too) and the block whose output it is.
  const System& system = diagram.system;
  std::vector<int> owner(static_cast<std::size_t>(system.signal_size()), -1);
  for (std::size_t b = 0; b < system.blocks().size(); ++b) {
    const SystemBlock& sb = system.blocks()[b];
    for (std::size_t p = 0; p < sb.output_offsets.size(); ++p)
      for (int e = 0; e < sb.block->output_ports()[p].width; ++e)
        owner[static_cast<std::size_t>(sb.output_offsets[p] + e)] = static_cast<int>(b);
  }
  const std::vector<LogColumn> resolved = resolve_log(system, diagram.log);
  Json columns = Json::array();
  std::map<std::string, Json> logged;  // block -> its columns
  std::size_t next = 0;
  for (const auto& [name, signal] : diagram.log) {
    const std::string port = signal.substr(0, signal.find('[', signal.rfind('.')));
    for (int i = 0; i < system.signal(signal).width; ++i, ++next) {
      const LogColumn& c = resolved.at(next);
      const int b = owner.at(static_cast<std::size_t>(c.offset));
      const std::string block = b < 0 ? "" : system.blocks()[b].name;
      columns.push_back({{"column", c.name}, {"port", port}, {"block", block}});
      logged[block].push_back(c.name);
    }
  }
  WrittenBlocks written;
  Json blocks = Json::array();
  for (const auto& sb : diagram.system.blocks()) {
    Json block = ports_of(sb);
    block["name"] = sb.name;
    block["type"] = sb.type;
    block["origin"] = sb.origin;
    block["params"] = written.params_at(sb.origin);
    block["continuous_states"] = sb.block->continuous_state_size();
    block["discrete_states"] = sb.block->discrete_state_size();
    block["discrete"] = sb.block->is_discrete();
    const auto it = logged.find(sb.name);
    block["logged"] = it == logged.end() ? Json::array() : it->second;
    blocks.push_back(std::move(block));
  }
  Json out = {{"file", file},
              {"name", diagram.name},
              {"description", diagram.description},
              {"blocks", blocks},
              {"columns", columns},
              {"figures", diagram.figures},
              {"conditions", conditions_of(diagram.conditions)}};
  const std::size_t count = diagram.system.blocks().size();
  if (count > max_drawn_blocks) {
    out["svg"] = nullptr;
    out["not_drawn"] = std::to_string(count) + " blocks, more than the " +
                       std::to_string(max_drawn_blocks) +
                       " a report draws (--max-drawn-blocks); the blocks are listed instead";
  } else {
    out["svg"] = draw_svg(to_dot(diagram), scratch_dir);
  }
  return out;
}

}  // namespace flotilla
