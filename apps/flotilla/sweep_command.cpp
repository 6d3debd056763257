#include "apps/flotilla/sweep_command.hpp"

#include <CLI/CLI.hpp>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>

#include "apps/flotilla/case_distribution.hpp"
#include "apps/flotilla/interrupts.hpp"
#include "apps/flotilla/report_command.hpp"
#include "framework/engine/error.hpp"
#include "framework/engine/message_text.hpp"
#include "framework/io/output_lock.hpp"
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
  app.add_flag("--report", report,
               "write DIR/report.html after the sweep (flotilla report, docs/report.md)");
  app.add_option("--max-blocks", max_blocks,
                 "refuse a diagram that expands to more blocks than this")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  limits.add_to(app);
}

namespace {

// Rank 0 checks DIR (check_output_folder, which may make and remove it to see that it can)
// and locks it (OutputLock: a second sweep into it is refused); every rank learns whether
// it could, so that none starts on a folder another sweep is using. Only rank 0 checks: a
// rank removing the folder it made for the check raced rank 0 opening the lock file.
std::optional<OutputLock> lock_output(const std::string& out, CaseDistribution& ranks) {
  std::optional<OutputLock> lock;
  std::string refused;
  if (ranks.rank() == 0) {
    try {
      check_output_folder(out, "--out");
      lock.emplace(out);
    } catch (const Error& e) {
      refused = e.what();
    }
  }
  if (!ranks.all(refused.empty()))
    throw Error(refused.empty() ? "the output directory '" + out + "' is in use" : refused);
  std::error_code ec;
  std::filesystem::create_directories(out, ec);  // the other ranks' view of it
  if (ranks.rank() == 0)                         // what an earlier sweep that did not complete left
    for (const char* stale : {"cases.csv.partial", "sweep.json.partial"})
      std::filesystem::remove(std::filesystem::path(out) / stale, ec);
  return lock;
}

void print_case(const SweepOptions& options, const SweepSpec& spec, const SweepCase& c,
                std::size_t count, const CaseDistribution& ranks, const CaseResult& r) {
  if (options.quiet) return;
  // One write per line: std::cerr is unbuffered, and the ranks of an mpirun share stderr,
  // so a line written piece by piece interleaves with another rank's.
  std::ostringstream line;
  line << "flotilla sweep: case " << c.index + 1 << "/" << count
       << (ranks.size() > 1 ? " (rank " + std::to_string(ranks.rank()) + ")" : "") << ": "
       << (c.group_key().empty() ? "" : c.group_key() + " ")
       << (c.seed ? spec.seed_parameter + "=" + std::to_string(*c.seed) + " " : "")
       << (r.completed ? "completed" : "FAILED: " + bounded_message(r.message)) << " in "
       << r.wall_seconds << " s\n";
  const std::string text = line.str();
  std::cerr.write(text.data(), static_cast<std::streamsize>(text.size()));
}

int run_sweep(const SweepOptions& options, CaseDistribution& ranks) {
  const auto start = std::chrono::steady_clock::now();
  SweepSpec spec = load_sweep(options.file);
  spec.command_line.t_final = options.t_final;
  if (options.seeds) spec.seed_count = *options.seeds;
  const std::vector<SweepCase> cases = expand_cases(spec);
  SweepRunner runner(spec, cases.front(), options.limits.limits, options.max_blocks);
  const std::optional<OutputLock> lock = lock_output(options.out, ranks);

  // Each rank appends its finished cases to a file of its own as it goes: what a sweep
  // that is stopped midway has done is kept (DIR/cases.rank<K>.partial.jsonl). SIGINT,
  // SIGTERM and SIGHUP stop the case running and the sweep.
  const std::string partial = (std::filesystem::path(options.out) /
                               ("cases.rank" + std::to_string(ranks.rank()) + ".partial.jsonl"))
                                  .string();
  std::ofstream progress(partial, std::ios::trunc);
  RunOptions run_options;
  run_options.interrupt = catch_interrupts();
  std::vector<CaseResult> local;
  for (const SweepCase& c : cases) {
    if (!ranks.owns(c.index)) continue;
    if (run_options.interrupt->load()) break;
    CaseResult r = runner.run(c, run_options);
    if (r.interrupted) break;
    local.push_back(std::move(r));
    progress << to_json(local.back()).dump() << "\n" << std::flush;
    if (!progress) throw Error("cannot write '" + partial + "'");
    print_case(options, spec, c, cases.size(), ranks, local.back());
  }
  progress.close();
  if (!progress) throw Error("cannot write '" + partial + "'");
  const bool complete = ranks.all(!run_options.interrupt->load());
  std::vector<CaseResult> all = ranks.gather(std::move(local));
  if (ranks.rank() == 0) {
    SweepRunInfo info;
    info.ranks = ranks.size();
    info.wall_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!complete) {
      write_interrupted_sweep_outputs(options.out, spec, cases, all, info);
      std::cerr << "flotilla: error: sweep " << options.file << " interrupted after " << all.size()
                << " of " << cases.size() << " cases: wrote " << options.out
                << "/cases.csv.partial and sweep.json.partial (the previous complete sweep's "
                   "files, if any, are untouched)\n";
      return 2;
    }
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
    if (options.report && write_report_after(options.out, 0) != 0) return 2;
  }
  if (!complete) return 2;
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
