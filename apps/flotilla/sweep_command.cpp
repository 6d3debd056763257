#include "apps/flotilla/sweep_command.hpp"

#include <CLI/CLI.hpp>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "apps/flotilla/case_distribution.hpp"
#include "framework/engine/error.hpp"
#include "framework/engine/message_text.hpp"
#include "framework/io/output_paths.hpp"
#include "framework/studies/sweep_report.hpp"
#include "framework/studies/sweep_runner.hpp"
#include "framework/studies/sweep_spec.hpp"

namespace flotilla::cli {

void SweepOptions::add_to(CLI::App& app) {
  app.add_option("sweep", file, "the sweep file (JSON, docs/sweeps.md)")->required();
  app.add_option("--out", out, "output directory")->capture_default_str();
  app.add_option("--t-final", t_final, "final time of every case [s] (overrides the files)")
      ->check(number_text());
  app.add_option("--seeds", seeds, "number of seeds (overrides the sweep file's)")
      ->check(CLI::Range(1, 1000000));
  app.add_flag("--quiet", quiet, "no line per case on standard error");
  app.add_option("--max-blocks", max_blocks,
                 "refuse a diagram that expands to more blocks than this")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  limits.add_to(app);
}

namespace {

int run_sweep(const SweepOptions& options, CaseDistribution& ranks) {
  const auto start = std::chrono::steady_clock::now();
  check_output_folder(options.out, "--out");
  SweepSpec spec = load_sweep(options.file);
  spec.command_line.t_final = options.t_final;
  if (options.seeds) spec.seed_count = *options.seeds;
  const std::vector<SweepCase> cases = expand_cases(spec);
  SweepRunner runner(spec, cases.front(), options.limits.limits, options.max_blocks);

  // Each rank appends its finished cases to a file of its own as it goes: what a sweep
  // that is stopped midway has done is kept (DIR/cases.rank<K>.partial.jsonl).
  std::error_code made;
  std::filesystem::create_directories(options.out, made);
  if (made)
    throw Error("--out " + options.out + ": cannot make the folder (" + made.message() + ")");
  const std::filesystem::path partial =
      std::filesystem::path(options.out) /
      ("cases.rank" + std::to_string(ranks.rank()) + ".partial.jsonl");
  std::ofstream progress(partial, std::ios::trunc);
  std::vector<CaseResult> local;
  for (const SweepCase& c : cases) {
    if (!ranks.owns(c.index)) continue;
    local.push_back(runner.run(c));
    const CaseResult& r = local.back();
    progress << to_json(r).dump() << "\n" << std::flush;
    if (!options.quiet)
      std::cerr << "flotilla sweep: case " << c.index + 1 << "/" << cases.size()
                << (ranks.size() > 1 ? " (rank " + std::to_string(ranks.rank()) + ")" : "") << ": "
                << (c.group_key().empty() ? "" : c.group_key() + " ")
                << (c.seed ? spec.seed_parameter + "=" + std::to_string(*c.seed) + " " : "")
                << (r.completed ? "completed" : "FAILED: " + bounded_message(r.message)) << " in "
                << r.wall_seconds << " s\n";
  }
  progress.close();
  std::vector<CaseResult> all = ranks.gather(std::move(local));
  if (ranks.rank() == 0) {
    SweepRunInfo info;
    info.ranks = ranks.size();
    info.wall_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    write_sweep_outputs(options.out, spec, cases, all, info);
    long failed = 0;
    for (const CaseResult& r : all) failed += r.completed ? 0 : 1;
    std::cout << "flotilla: sweep " << options.file << ": " << all.size() << " cases, " << failed
              << " failed, " << ranks.size() << (ranks.size() == 1 ? " process, " : " ranks, ")
              << info.wall_seconds << " s\n"
              << "flotilla: wrote " << options.out << "/cases.csv, summary.md, summary.json, "
              << "sweep.json\n";
    if (failed > 0)
      std::cerr << "flotilla: warning: " << failed
                << " case(s) failed; their reasons are in cases.csv\n";
  }
  std::filesystem::remove(partial);
  return 0;
}

}  // namespace

int sweep_command(const SweepOptions& options) {
  std::unique_ptr<CaseDistribution> ranks = make_case_distribution();
  try {
    return run_sweep(options, *ranks);
  } catch (const Error& e) {
    // Every rank reads the same files and fails alike; rank 0 reports.
    if (ranks->rank() == 0) std::cerr << "flotilla: error: " << bounded_message(e.what()) << "\n";
    return 2;
  }
}

}  // namespace flotilla::cli
