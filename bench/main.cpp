// flotilla_bench: the framework's overhead against a hand-fused baseline, the cost of
// formations of N vessels, an Fcn block's expression against the same expression from
// primitive blocks, a plugin's block, linearization, mass chains and a sweep's per-case
// overhead. Prints tables (Markdown); run from the repository root.
#include <CLI/CLI.hpp>
#include <iostream>

#include "apps/allocator/program_allocator.hpp"
#include "bench/baseline_comparison.hpp"
#include "bench/chain_scaling.hpp"
#include "bench/fcn_comparison.hpp"
#include "bench/linearization_scaling.hpp"
#include "bench/plugin_comparison.hpp"
#include "bench/scaling.hpp"
#include "bench/sweep_overhead.hpp"
#include "blocks/builtin_blocks.hpp"
#include "framework/engine/error.hpp"

int main(int argc, char** argv) {
  flotilla::prefer_large_pages();
  flotilla::link_builtin_blocks();
  CLI::App app{
      "flotilla_bench: diagram against hand-fused baseline, formation scaling, and the Fcn block "
      "against primitive blocks, a plugin's block against the compiled-in one, and linearizing "
      "formations"};
  flotilla::bench::BaselineComparisonOptions comparison;
  flotilla::bench::ScalingOptions scaling;
  flotilla::bench::FcnComparisonOptions fcn;
  bool skip_comparison = false;
  bool skip_scaling = false;
  bool skip_fcn = false;
  flotilla::bench::PluginComparisonOptions plugin;
  plugin.plugin = FLOTILLA_BENCH_PLUGIN;
  bool skip_plugin = false;
  flotilla::bench::LinearizationScalingOptions linearization;
  bool skip_linearization = false;
  flotilla::bench::ChainScalingOptions chain;
  bool skip_chain = false;
  flotilla::bench::SweepOverheadOptions sweep;
  bool skip_sweep = false;
  app.add_option("--repeats", comparison.repeats, "runs of the diagram and of the baseline each")
      ->check(CLI::PositiveNumber);
  app.add_option("--t-final", comparison.t_final, "horizon of the five-vessel runs [s]")
      ->check(CLI::PositiveNumber);
  app.add_option("--comparison-linear-solver", comparison.linear_solver,
                 "linear solver of the five-vessel runs (default: the diagram file's)");
  app.add_option("--rhs-calls", comparison.rhs_calls, "calls per timing of one right-hand side")
      ->check(CLI::PositiveNumber);
  app.add_option("--vessels", scaling.vessels, "formation sizes of the scaling runs")
      ->delimiter(',');
  app.add_option("--scaling-t-final", scaling.t_final, "horizon of every scaling run [s]")
      ->check(CLI::PositiveNumber);
  app.add_option("--linear-solver", scaling.linear_solver,
                 "linear solver of the scaling runs: auto, dense, klu, krylov");
  app.add_option("--topology", scaling.topology, "graph of the scaling runs: tree, chain, ring");
  app.add_option("--work-dir", scaling.work_directory,
                 "where the generated diagrams go (formations and mass chains)");
  app.add_flag("--skip-comparison", skip_comparison, "only the scaling runs");
  app.add_flag("--skip-scaling", skip_scaling, "only the diagram against the baseline");
  app.add_flag("--skip-fcn", skip_fcn, "no Fcn block against primitive blocks");
  app.add_option("--fcn-rhs-calls", fcn.rhs_calls, "calls per timing of the Fcn comparison")
      ->check(CLI::PositiveNumber);
  app.add_flag("--skip-plugin", skip_plugin, "no plugin block against the compiled-in one");
  app.add_option("--plugin", plugin.plugin, "the test plugin of the plugin comparison")
      ->capture_default_str();
  app.add_option("--plugin-rhs-calls", plugin.rhs_calls,
                 "calls per timing of the plugin comparison")
      ->check(CLI::PositiveNumber);
  app.add_option("--linearization-vessels", linearization.vessels,
                 "formation sizes of the linearization runs")
      ->delimiter(',');
  app.add_flag("--skip-linearization", skip_linearization, "no linearization of formations");
  app.add_option("--masses", chain.masses, "mass chain sizes (flotilla chain)")->delimiter(',');
  app.add_option("--chain-repeats", chain.repeats, "runs per mass chain (the fastest counts)")
      ->check(CLI::PositiveNumber);
  app.add_flag("--skip-chain", skip_chain, "no mass chains");
  app.add_option("--sweep-cases", sweep.cases, "cases of the sweep overhead's sweep")
      ->check(CLI::Range(2, 10000));
  app.add_flag("--skip-sweep", skip_sweep, "no sweep overhead");
  CLI11_PARSE(app, argc, argv);
  std::cout << "allocator: " << flotilla::allocator_in_use() << "\n\n";
  chain.work_directory = scaling.work_directory;
  try {
    bool ok = true;
    if (!skip_comparison) ok = flotilla::bench::compare_with_baseline(comparison, std::cout) && ok;
    if (!skip_comparison && !skip_scaling) std::cout << "\n";
    if (!skip_scaling) ok = flotilla::bench::measure_scaling(scaling, std::cout) && ok;
    if (!skip_fcn && !(skip_comparison && skip_scaling)) std::cout << "\n";
    if (!skip_fcn) ok = flotilla::bench::compare_fcn_with_blocks(fcn, std::cout) && ok;
    if (!skip_plugin) std::cout << "\n";
    if (!skip_plugin) ok = flotilla::bench::compare_plugin_with_compiled(plugin, std::cout) && ok;
    if (!skip_linearization) std::cout << "\n";
    if (!skip_linearization)
      ok = flotilla::bench::measure_linearization(linearization, std::cout) && ok;
    if (!skip_chain) std::cout << "\n";
    if (!skip_chain) ok = flotilla::bench::measure_chain_scaling(chain, std::cout) && ok;
    if (!skip_sweep) std::cout << "\n";
    if (!skip_sweep) ok = flotilla::bench::measure_sweep_overhead(sweep, std::cout) && ok;
    return ok ? 0 : 2;
  } catch (const flotilla::Error& e) {
    std::cerr << "flotilla_bench: error: " << e.what() << "\n";
    return 2;
  }
}
