// flotilla: run, check, list and draw block diagrams, write formation and mass chain diagrams,
// run sweeps.
#include <CLI/CLI.hpp>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <new>

#include "apps/allocator/program_allocator.hpp"
#include "apps/flotilla/chain_command.hpp"
#include "apps/flotilla/interrupts.hpp"
#include "apps/flotilla/linearize_command.hpp"
#include "apps/flotilla/options.hpp"
#include "apps/flotilla/progress.hpp"
#include "apps/flotilla/report_command.hpp"
#include "apps/flotilla/sweep_command.hpp"
#include "apps/flotilla/trim_command.hpp"
#include "blocks/builtin_blocks.hpp"
#include "framework/engine/error.hpp"
#include "framework/engine/message_text.hpp"
#include "framework/engine/plugins.hpp"
#include "framework/engine/registry.hpp"
#include "framework/engine/version.hpp"
#include "framework/io/describe.hpp"
#include "framework/io/output_paths.hpp"
#include "framework/io/run_output.hpp"
#include "framework/io/unused_outputs.hpp"
#include "framework/studies/comparison.hpp"
#include "framework/studies/run_directory.hpp"
#include "framework/studies/saved_state.hpp"

namespace {

int run_command(const flotilla::cli::DiagramOptions& d, const flotilla::cli::SolverOptions& s,
                const flotilla::RunLimits& limits, const std::string& out_dir,
                const std::string& save_state, bool report) {
  flotilla::check_output_folder(out_dir, "--out");
  if (!save_state.empty()) flotilla::check_output_file(save_state, "--save-state");
  flotilla::LoadedDiagram diagram = flotilla::load_diagram(d.diagram, d.load_options());
  if (!diagram.conditions.empty()) {
    std::cout << flotilla::conditions_summary(diagram.conditions) << std::flush;
    std::cerr << flotilla::failing_conditions_warning(diagram.conditions);
  }
  flotilla::SolverSettings settings = diagram.solver;
  s.apply(settings);
  const std::atomic<bool>* interrupted = flotilla::cli::catch_interrupts();
  flotilla::check_run_limits(diagram, settings, limits, flotilla::command_line_option);
  flotilla::RunResult result;
  {
    flotilla::cli::ProgressBar bar(settings.start_time, settings.final_time);  // ends its line
    flotilla::RunOptions options;
    options.progress = [&](double t) { bar.update(t); };
    options.interrupt = interrupted;
    // A completed run's final state, for `flotilla linearize --state`.
    const auto save = [&](const flotilla::Simulator& simulator, const flotilla::RunResult& r) {
      if (save_state.empty() || !flotilla::ran_to_end(r.status)) return;
      flotilla::write_json_file(
          save_state, flotilla::saved_state_json(diagram.system, simulator, r.end_time, d.diagram));
    };
    result = flotilla::run_to_directory(diagram, settings, out_dir, options, limits, save);
  }
  const auto& st = result.stats;
  std::cout.precision(10);
  std::cout << "flotilla: " << to_string(result.status) << " at t = " << result.end_time << ": "
            << st.steps << " steps, " << st.rhs_evaluations << " right-hand sides, "
            << st.discrete_hits << " sample hits, " << st.output_rows << " rows, "
            << st.wall_seconds << " s\n";
  // Only a completed run replaces the folder's signals.csv and run.json.
  const bool completed = flotilla::ran_to_end(result.status);
  const std::string suffix = completed ? "" : ".partial";
  std::cout << "flotilla: wrote " << out_dir << "/signals.csv" << suffix << " and " << out_dir
            << "/run.json" << suffix << "\n";
  if (completed && !save_state.empty())
    std::cout << "flotilla: wrote " << save_state << " (the state at t = " << result.end_time
              << ")\n";
  if (!completed)
    std::cerr << "flotilla: error: " << flotilla::bounded_message(d.diagram + ": " + result.message)
              << "\n";
  const int code = completed ? 0 : 2;
  return report ? flotilla::cli::write_report_after(out_dir, code) : code;
}

int compare_command(const flotilla::cli::DiagramOptions& d, const flotilla::cli::SolverOptions& s,
                    const flotilla::RunLimits& limits, const std::string& out_dir, bool figures,
                    bool report) {
  flotilla::check_output_folder(out_dir, "--out");
  flotilla::ComparisonRequest request;
  request.limits = limits;
  request.diagram = d.diagram;
  request.directory = out_dir;
  request.figures = figures;
  // The one --variant with a list of choices is compared; the others are fixed.
  flotilla::cli::DiagramOptions fixed = d;
  fixed.variants.clear();
  for (const auto& v : d.variants) {
    const auto eq = v.find('=');
    if (eq != std::string::npos && v.find(',', eq) != std::string::npos) {
      if (!request.variant.empty())
        throw flotilla::DiagramError("compare: only one --variant may list several choices (got " +
                                     request.variant + " and " + v.substr(0, eq) + ")");
      request.variant = v.substr(0, eq);
      std::string list = v.substr(eq + 1);
      for (std::size_t start = 0;;) {
        const auto comma = list.find(',', start);
        const std::string choice = list.substr(start, comma - start);
        if (choice.empty())
          throw flotilla::DiagramError("compare: --variant " + v + ": an empty choice");
        request.choices.push_back(choice);
        if (comma == std::string::npos) break;
        start = comma + 1;
      }
    } else {
      fixed.variants.push_back(v);
    }
  }
  if (request.variant.empty())
    throw flotilla::DiagramError(
        "compare: name the variant to compare and its choices, e.g. --variant "
        "adaptation=pndsc,ndsc");
  request.fixed = fixed.load_options();
  request.adjust_solver = [&](flotilla::SolverSettings& settings) { s.apply(settings); };
  const std::atomic<bool>* interrupted = flotilla::cli::catch_interrupts();
  std::vector<std::unique_ptr<flotilla::cli::ProgressBar>> bars;
  request.run_options = [&](const std::string& choice, const flotilla::SolverSettings& settings) {
    std::cout << "flotilla: running " << request.variant << " = " << choice << "\n" << std::flush;
    bars.clear();  // ends the previous bar's line
    bars.push_back(
        std::make_unique<flotilla::cli::ProgressBar>(settings.start_time, settings.final_time));
    flotilla::RunOptions options;
    auto* bar = bars.back().get();
    options.progress = [bar](double t) { bar->update(t); };
    options.interrupt = interrupted;
    return options;
  };
  const flotilla::ComparisonResult result = flotilla::run_comparison(request);
  bars.clear();
  for (const auto& [choice, run] : result.runs)
    std::cout << "flotilla: " << choice << ": " << to_string(run.status) << ", " << run.stats.steps
              << " steps, " << run.stats.wall_seconds << " s\n";
  std::cout << "flotilla: wrote " << result.table_path << "\n";
  for (const auto& p : result.figure_paths) std::cout << "flotilla: wrote " << p << "\n";
  if (!result.all_completed) {
    for (const auto& [choice, run] : result.runs)
      if (!flotilla::ran_to_end(run.status))
        std::cerr << "flotilla: error: "
                  << flotilla::bounded_message(d.diagram + ": " + request.variant + " = " + choice +
                                               ": " + run.message)
                  << "\n";
  }
  const int code = result.all_completed ? 0 : 2;
  return report ? flotilla::cli::write_report_after(out_dir, code) : code;
}

int formation_command(const flotilla::cli::FormationOptions& options) {
  flotilla::check_output_file(options.out, "--out");
  const flotilla::generators::FormationSpec spec = options.spec();
  flotilla::generators::write_formation(spec, options.vessel_subsystem, options.out);
  std::cout << "flotilla: wrote " << options.out << ": " << spec.vessels << " vessels, "
            << to_string(spec.topology) << " graph, " << to_string(spec.layout) << " layout, "
            << (flotilla::generators::logs_every_vessel(spec) ? "every vessel" : "a summary")
            << " logged\n";
  return 0;
}

int blocks_command(const std::string& only) {
  const auto& registry = flotilla::Registry::global();
  bool found = false;
  for (const flotilla::BlockType* t : registry.all()) {
    if (!only.empty() && t->name != only) continue;
    found = true;
    std::cout << t->name << "  [" << t->category << "]  " << t->summary << "\n";
    if (const std::string origin = registry.origin(t->name); !origin.empty())
      std::cout << "    from plugin " << origin << "\n";
    for (const auto& p : t->inputs)
      std::cout << "    in   " << p.name << " (" << p.width << "): " << p.doc << "\n";
    for (const auto& p : t->outputs)
      std::cout << "    out  " << p.name << " (" << p.width << "): " << p.doc << "\n";
    for (const auto& p : t->params)
      std::cout << "    param " << p.name << " : " << p.type
                << (p.default_value.empty() ? " (required)" : " = " + p.default_value) << "  "
                << p.doc << "\n";
    std::cout << "\n";
  }
  if (!found && !only.empty()) throw flotilla::DiagramError(registry.unknown_type_message(only));
  return 0;
}

// Every command's printing reaches standard output or the command fails: a full device
// (`> /dev/full`) would otherwise lose it with exit code 0.
int check_standard_output(int code) {
  // A write that failed earlier left the stream bad (its reason is long gone from errno);
  // else the last flush tells.
  bool failed = !std::cout || std::ferror(stdout) != 0;
  int error = 0;
  if (!failed) {
    errno = 0;
    std::cout.flush();
    failed = !std::cout || std::fflush(stdout) != 0 || std::ferror(stdout) != 0;
    error = errno;
  }
  if (!failed) return code;
  std::cerr << "flotilla: error: cannot write to standard output"
            << (error != 0 ? std::string(": ") + std::strerror(error) : std::string()) << "\n";
  return 2;
}

int flotilla_main(int argc, char** argv) {
  CLI::App app{"flotilla: block-diagram simulation with CVODE, from JSON diagram files"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("flotilla ") + flotilla::kFlotillaVersion +
                                        " (plugin ABI " +
                                        std::to_string(FLOTILLA_PLUGIN_ABI_VERSION) +
                                        "; allocator: " + flotilla::allocator_in_use() + ")");
  // Plugins (docs/extending.md), before any command or after it: `flotilla run --plugin F`.
  std::vector<std::string> plugins;
  app.add_option("--plugin", plugins,
                 "load block types from this plugin (a shared library; a relative name not "
                 "found from the working folder is searched in FLOTILLA_PLUGIN_PATH); "
                 "repeatable")
      ->type_name("FILE");
  app.fallthrough();

  flotilla::cli::DiagramOptions run_diagram;
  flotilla::cli::SolverOptions run_solver;
  flotilla::cli::LimitOptions run_limits;
  std::string out_dir = "out/run";
  auto* run = app.add_subcommand("run", "run a diagram: writes DIR/signals.csv and DIR/run.json");
  run_diagram.add_to(*run);
  run_solver.add_to(*run);
  run_limits.add_to(*run);
  run->add_option("--out", out_dir, "output directory")->capture_default_str();
  std::string save_state;
  run->add_option("--save-state", save_state,
                  "write the final state (continuous, discrete, modes) to FILE (JSON), for "
                  "flotilla linearize --state")
      ->type_name("FILE");
  bool run_report = false;
  run->add_flag("--report", run_report,
                "write DIR/report.html after the run (flotilla report, docs/report.md)");

  flotilla::cli::DiagramOptions compare_diagram;
  flotilla::cli::SolverOptions compare_solver;
  flotilla::cli::LimitOptions compare_limits;
  std::string compare_dir = "out/compare";
  bool no_figures = false;
  auto* compare = app.add_subcommand(
      "compare",
      "run a diagram once per choice of a variant (--variant name=a,b) and compare: "
      "DIR/<choice>/, DIR/comparison.md, DIR/figures/");
  compare_diagram.add_to(*compare);
  compare_solver.add_to(*compare);
  compare_limits.add_to(*compare);
  compare->add_option("--out", compare_dir, "output directory")->capture_default_str();
  compare->add_flag("--no-figures", no_figures, "skip the figures (gnuplot)");
  bool compare_report = false;
  compare->add_flag("--report", compare_report,
                    "write DIR/report.html after the runs (flotilla report, docs/report.md)");

  flotilla::cli::DiagramOptions check_diagram;
  auto* check = app.add_subcommand(
      "check", "build a diagram without running it; print blocks, states, sample times, order");
  check_diagram.add_to(*check);

  std::string only_type;
  auto* blocks =
      app.add_subcommand("blocks", "list the block types with their ports and parameters");
  blocks->add_option("type", only_type, "show only this type");

  flotilla::cli::DiagramOptions graph_diagram;
  std::string dot_path;
  auto* graph = app.add_subcommand("graph", "write the diagram as Graphviz DOT");
  graph_diagram.add_to(*graph);
  graph->add_option("-o,--output", dot_path, "DOT file (default: standard output)");

  flotilla::cli::FormationOptions formation_options;
  auto* formation = app.add_subcommand(
      "formation", "write a formation diagram of N vessels (docs/formations.md)");
  formation_options.add_to(*formation);

  flotilla::cli::ChainOptions chain_options;
  auto* chain =
      app.add_subcommand("chain",
                         "write a chain of N masses from small blocks, for measuring the engine "
                         "(docs/performance.md)");
  chain_options.add_to(*chain);

  flotilla::cli::SweepOptions sweep_options;
  auto* sweep = app.add_subcommand(
      "sweep",
      "run every case of a sweep file (variants x parameters x seeds; docs/sweeps.md): "
      "DIR/cases.csv, DIR/summary.md and .json; under mpirun the cases are shared by the ranks");
  sweep_options.add_to(*sweep);

  flotilla::cli::LinearizeOptions linearize_options;
  auto* linearize = app.add_subcommand(
      "linearize",
      "linearize a diagram about operating points: DIR/linearization.json (A, B, C, D and the "
      "eigenvalues of A; docs/analysis.md)");
  linearize_options.add_to(*linearize);

  flotilla::cli::TrimOptions trim_options;
  auto* trim = app.add_subcommand(
      "trim",
      "find a steady state xdot = 0 by KINSOL, states or outputs fixed and inputs solved for: "
      "DIR/trim.json (docs/trim.md)");
  trim_options.add_to(*trim);

  flotilla::cli::ReportCommandOptions report_options;
  auto* report = app.add_subcommand(
      "report",
      "write DIR/report.html for a folder of run, compare or sweep: the diagram drawn, every "
      "signal plotted, the run's settings; one file that opens offline (docs/report.md)");
  report_options.add_to(*report);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }

  try {
    for (const auto& p : plugins) {
      try {
        flotilla::load_plugin(flotilla::find_plugin(p, ""));
      } catch (const flotilla::DiagramError& e) {
        throw flotilla::DiagramError(std::string("--plugin: ") + e.what());
      }
    }
    if (*run)
      return run_command(run_diagram, run_solver, run_limits.limits, out_dir, save_state,
                         run_report);
    if (*compare)
      return compare_command(compare_diagram, compare_solver, compare_limits.limits, compare_dir,
                             !no_figures, compare_report);
    if (*check) {
      const auto diagram =
          flotilla::load_diagram(check_diagram.diagram, check_diagram.load_options());
      std::cout << flotilla::describe(diagram);
      // Through C's stderr: std::cerr would flush std::cout first (it is tied), and a failed
      // flush there would lose its reason before check_standard_output() reports it.
      const std::string warning =
          flotilla::unused_outputs_warning(flotilla::unused_outputs(diagram)) +
          flotilla::failing_conditions_warning(diagram.conditions);
      std::fputs(warning.c_str(), stderr);
      return 0;
    }
    if (*blocks) return blocks_command(only_type);
    if (*linearize) return flotilla::cli::linearize_command(linearize_options);
    if (*trim) return flotilla::cli::trim_command(trim_options);
    if (*report) return flotilla::cli::report_command(report_options);
    if (*formation) return formation_command(formation_options);
    if (*chain) return flotilla::cli::chain_command(chain_options);
    if (*sweep) return flotilla::cli::sweep_command(sweep_options);
    if (*graph) {
      if (!dot_path.empty()) flotilla::check_output_file(dot_path, "-o");
      const auto diagram =
          flotilla::load_diagram(graph_diagram.diagram, graph_diagram.load_options());
      const std::string dot = flotilla::to_dot(diagram);
      if (dot_path.empty()) {
        std::cout << dot;
      } else {
        flotilla::write_file(dot_path, dot);  // in place: -o may name a device
      }
      return 0;
    }
  } catch (const flotilla::Error& e) {
    // The message's names are escaped and shortened where it was made; its length is
    // bounded here, whatever made it.
    std::cerr << "flotilla: error: " << flotilla::bounded_message(e.what()) << "\n";
    return 2;
  } catch (const std::filesystem::filesystem_error& e) {
    // A path that the checks before the work did not foresee (a folder removed meanwhile).
    std::cerr << "flotilla: error: " << flotilla::bounded_message(e.path1().string()) << ": "
              << flotilla::bounded_message(e.code().message()) << "\n";
    return 2;
  } catch (const std::bad_alloc&) {
    // What the limits (--max-blocks, --max-log-bytes, ...) did not foresee.
    std::cerr << "flotilla: error: out of memory: the diagram or its run needs more memory than "
                 "this machine gives (see the limits in docs/diagram-format.md)\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "flotilla: internal error: " << flotilla::bounded_message(e.what()) << "\n";
    return 2;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  flotilla::prefer_large_pages();
  flotilla::link_builtin_blocks();
  return check_standard_output(flotilla_main(argc, argv));
}
