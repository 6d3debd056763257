#include "framework/io/run_output.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "framework/engine/error.hpp"
#include "framework/engine/plugins.hpp"
#include "framework/engine/version.hpp"

namespace flotilla {

namespace fs = std::filesystem;

Json run_report(const LoadedDiagram& diagram, const SolverSettings& s, const RunResult& result) {
  Json report;
  report["flotilla_version"] = kFlotillaVersion;
  report["diagram"] = diagram.file;
  if (!diagram.name.empty()) report["name"] = diagram.name;
  report["status"] = to_string(result.status);
  if (!result.message.empty()) report["message"] = result.message;
  report["end_time"] = result.end_time;
  const RunStats& st = result.stats;
  report["statistics"] = {
      {"steps", st.steps},
      {"rhs_evaluations", st.rhs_evaluations},
      {"linear_solver", st.linear_solver},
      {"jacobian_evaluations", st.jacobian_evaluations},
      {"jacobian_nonzeros", st.jacobian_nonzeros},
      {"jacobian_column_groups", st.jacobian_column_groups},
      {"symbolic_analyses", st.symbolic_analyses},
      {"linear_setups", st.linear_setups},
      {"linear_iterations", st.linear_iterations},
      {"jacobian_vector_products", st.jacobian_vector_products},
      {"linear_rhs_evaluations", st.linear_rhs_evaluations},
      {"nonlinear_iterations", st.nonlinear_iterations},
      {"nonlinear_convergence_failures", st.nonlinear_convergence_failures},
      {"error_test_failures", st.error_test_failures},
      {"discrete_hits", st.discrete_hits},
      {"events", st.events},
      {"time_events", st.time_events},
      {"reinitializations", st.reinitializations},
      {"output_rows", st.output_rows},
      {"wall_seconds", st.wall_seconds},
  };
  report["solver"] = {
      {"method", to_string(s.method)},
      {"linear_solver", to_string(s.linear_solver)},
      {"rtol", s.relative_tolerance},
      {"atol", s.absolute_tolerance},
      {"max_step", s.max_step},
      {"initial_step", s.initial_step},
      {"min_step", s.min_step},
      {"max_steps", s.max_steps},
      {"rk4_step", s.rk4_step},
      {"t_start", s.start_time},
      {"t_final", s.final_time},
      {"output_interval", s.output_interval},
      {"zero_crossing_control", to_string(s.zero_crossing_control)},
      {"max_consecutive_zero_crossings", s.max_consecutive_zero_crossings},
      {"zero_crossing_time_tolerance", s.zero_crossing_time_tolerance},
  };
  // The blocks' own "atol" and "nonnegative" over the solver's (see state_options.hpp).
  Json state_options = Json::array();
  for (const SystemBlock& sb : diagram.system.blocks()) {
    const StateOptions& o = sb.state_options;
    if (o.empty()) continue;
    Json entry = {{"block", sb.name}, {"nonnegative", o.nonnegative}};
    if (!o.absolute_tolerance.empty())
      entry["atol"] = o.absolute_tolerance.size() == 1 ? Json(o.absolute_tolerance[0])
                                                       : Json(o.absolute_tolerance);
    state_options.push_back(std::move(entry));
  }
  report["solver"]["state_options"] = std::move(state_options);
  Json variants = Json::object();
  for (const auto& v : diagram.variants) variants[v.path] = v.choice;
  report["variants"] = variants;
  report["parameters"] = diagram.parameters;
  // The plugins of the diagram's files and of the command line (--plugin), with the
  // Flotilla each was built against.
  Json plugins = Json::array();
  for (const LoadedPlugin& p : loaded_plugins())
    plugins.push_back(
        {{"file", p.path}, {"built_against", p.flotilla_version}, {"types", p.types}});
  report["plugins"] = std::move(plugins);
  if (!diagram.conditions.empty()) report["conditions"] = conditions_json(diagram.conditions);
  report["size"] = {{"blocks", diagram.system.blocks().size()},
                    {"continuous_states", diagram.system.state_size()},
                    {"discrete_states", diagram.system.discrete_state_size()},
                    {"signals", diagram.system.signal_size()}};
  return report;
}

void move_into_place(const std::string& from, const std::string& to) {
  std::error_code ec;
  fs::rename(from, to, ec);
  if (ec) throw Error("cannot move '" + from + "' to '" + to + "': " + ec.message());
}

void write_file(const std::string& path, const std::string& text) {
  errno = 0;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (out) out << text;
  if (out) out.close();
  if (!out) {
    const int error = errno;
    throw Error("cannot write '" + path + "'" +
                (error != 0 ? ": " + std::string(std::strerror(error)) : std::string()));
  }
}

void write_file_atomically(const std::string& path, const std::string& text) {
  const std::string partial = path + ".partial";
  try {
    write_file(partial, text);
  } catch (const Error&) {
    std::error_code ec;
    fs::remove(partial, ec);  // half a file is no use to anyone
    throw;
  }
  move_into_place(partial, path);
}

void write_json_file(const std::string& path, const Json& value) {
  write_file_atomically(path, value.dump(2) + "\n");
}

}  // namespace flotilla
