#include "bench/plugin_comparison.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <vector>

#include "bench/null_sink.hpp"
#include "bench/rhs_timing.hpp"
#include "framework/engine/plugins.hpp"
#include "framework/engine/registry.hpp"
#include "framework/io/json_loader.hpp"
#include "tests/plugins/first_order_lag.hpp"

// The plugin's block, compiled into this program under another name.
FLOTILLA_REGISTER_BLOCK(compiled_lag,
                        (::flotilla::test_plugin::first_order_lag_type("CompiledLag")))

namespace flotilla::bench {

namespace {

// A chain of `lags` lags of `type` on a constant input, written to `path`.
void write_chain(const std::string& path, const std::string& type, int lags) {
  Json blocks = Json::array({{{"name", "u"}, {"type", "Constant"}, {"params", {{"value", 1.0}}}}});
  Json connections = Json::array();
  std::string previous = "u.y";
  for (int i = 0; i < lags; ++i) {
    const std::string name = "lag" + std::to_string(i);
    blocks.push_back({{"name", name},
                      {"type", type},
                      {"params", {{"gain", 1.0}, {"time_constant", 0.5 + 0.01 * i}}}});
    connections.push_back({{"from", previous}, {"to", name + ".u"}});
    previous = name + ".y";
  }
  const Json diagram = {{"blocks", blocks},
                        {"connections", connections},
                        {"log", {{"y", previous}}},
                        {"solver", {{"t_final", 10.0}, {"output_interval", 1.0}}}};
  std::ofstream(path) << diagram.dump(2) << "\n";
}

struct Chain {
  LoadedDiagram loaded;
  std::vector<double> per_rhs;
};

bool measure(Chain& c, const PluginComparisonOptions& options, std::ostream& out) {
  SolverSettings short_run = c.loaded.solver;
  short_run.final_time = short_run.start_time + short_run.output_interval;
  Simulator sim(c.loaded.system, short_run);
  CountingSink sink;
  const RunResult result = sim.run({}, sink);
  if (result.status != RunResult::Status::kCompleted) {
    out << "run failed: " << result.message << "\n";
    return false;
  }
  c.per_rhs.push_back(seconds_per_rhs(sim, short_run.final_time, sim.state(), options.rhs_calls));
  return true;
}

}  // namespace

bool compare_plugin_with_compiled(const PluginComparisonOptions& options, std::ostream& out) {
  load_plugin(options.plugin);
  const std::filesystem::path folder =
      std::filesystem::temp_directory_path() / "flotilla_bench_plugin";
  std::filesystem::create_directories(folder);
  write_chain((folder / "plugin.json").string(), "PluginLag", options.lags);
  write_chain((folder / "compiled.json").string(), "CompiledLag", options.lags);
  Chain plugin{load_diagram((folder / "plugin.json").string()), {}};
  Chain compiled{load_diagram((folder / "compiled.json").string()), {}};
  std::filesystem::remove_all(folder);
  for (int r = 0; r < options.repeats; ++r)
    if (!measure(plugin, options, out) || !measure(compiled, options, out)) return false;
  const double p = 1e9 * median(plugin.per_rhs), c = 1e9 * median(compiled.per_rhs);
  out << "A plugin's block against the same block compiled in: a chain of " << options.lags
      << " first-order lags (" << options.plugin << "), " << options.repeats
      << " timings of each, alternating; medians; " << options.rhs_calls
      << " right-hand sides per timing\n\n";
  char line[200];
  out << "| quantity                  |     plugin |   compiled |   ratio |\n";
  out << "|---------------------------|-----------:|-----------:|--------:|\n";
  std::snprintf(line, sizeof line, "| one right-hand side [ns]  | %10.1f | %10.1f | %7.3f |\n", p,
                c, c > 0 ? p / c : 0.0);
  out << line;
  std::snprintf(line, sizeof line, "| per block [ns]            | %10.2f | %10.2f |         |\n",
                p / options.lags, c / options.lags);
  out << line << "\nratio = plugin / compiled\n";
  return true;
}

}  // namespace flotilla::bench
