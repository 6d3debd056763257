// `flotilla report`: the model a report carries (the folder's files, the diagram's blocks and
// drawing), the HTML that inlines it, and the errors (exit code 2, the folder or file named,
// the previous report kept). The page itself is tested in Chromium (browser_test.mjs).
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "framework/engine/error.hpp"
#include "framework/studies/report.hpp"
#include "tests/support/diagram_json.hpp"
#include "tests/support/test_support.hpp"

namespace flotilla::report_test {
namespace {

namespace fs = std::filesystem;

std::string msd() {
  return test::source_dir() + "/diagrams/examples/mass_spring_damper.json";
}

// A run of the mass-spring-damper into a fresh folder.
std::string run_folder(const std::string& name) {
  const std::string out = test::temp_dir(name);
  const auto r = test::run_flotilla("run " + msd() + " --t-final 2 --out " + out);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return out;
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

using test::block_named;  // tests/support/diagram_json.hpp

void write(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

TEST(Report, ARunsModelCarriesItsFilesAndItsDiagram) {
  const std::string out = run_folder("report_run");
  const Json model = report_model(out, {});
  EXPECT_EQ(model["kind"], "run");
  ASSERT_EQ(model["runs"].size(), 1u);
  EXPECT_EQ(model["runs"][0]["csv"], test::read_file(out + "/signals.csv"));
  EXPECT_EQ(model["runs"][0]["run"]["status"], "completed");
  EXPECT_EQ(model["runs"][0]["metrics"], Json::parse(test::read_file(out + "/metrics.json")));
  const Json& d = model["diagrams"][0];
  // The three blocks `flotilla check` counts, each a node of the drawing.
  ASSERT_EQ(d["blocks"].size(), 3u);
  const std::string svg = d["svg"].get<std::string>();
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_EQ(count(svg, "class=\"node\""), 3u);
  EXPECT_EQ(count(svg, "class=\"cluster\""), 1u);  // the plant subsystem
  for (const auto& b : d["blocks"])
    EXPECT_NE(svg.find("<title>" + b["name"].get<std::string>() + "</title>"), std::string::npos);
  // The force block's parameters as its file writes them, and the columns logged from it.
  const Json& force = block_named(d, "force");
  EXPECT_EQ(force["type"], "Step");
  EXPECT_TRUE(force["params"].is_object());
  EXPECT_EQ(force["logged"], Json({"F"}));
  EXPECT_EQ(force["outputs"][0]["name"], "y");
  EXPECT_EQ(block_named(d, "plant/dynamics")["inputs"][0]["source"], "force.y");
  EXPECT_EQ(block_named(d, "plant/dynamics")["continuous_states"], 2);
  EXPECT_EQ(d["columns"][0],
            Json({{"column", "x"}, {"port", "plant/position.y"}, {"block", "plant/split"}}));
  // Logged through the subsystem's port, x is the Demux's output: its panel lists it.
  EXPECT_EQ(block_named(d, "plant/split")["logged"], Json({"x", "v"}));
}

TEST(Report, ACompareCarriesEveryChoiceAndTheComparedVariant) {
  const std::string out = test::temp_dir("report_compare");
  const auto r = test::run_flotilla("compare " + msd() +
                                    " --variant force=step,sine --t-final 2 --no-figures --out " +
                                    out + " --report");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("flotilla: wrote " + out + "/report.html (the compare's report"),
            std::string::npos)
      << r.out;
  const Json model = report_model(out, {});
  EXPECT_EQ(model["kind"], "compare");
  EXPECT_EQ(model["variant"], "force");
  ASSERT_EQ(model["runs"].size(), 2u);
  EXPECT_EQ(model["runs"][0]["name"], "step");
  EXPECT_EQ(model["runs"][1]["name"], "sine");
  EXPECT_EQ(model["runs"][1]["csv"], test::read_file(out + "/sine/signals.csv"));
  ASSERT_EQ(model["diagrams"].size(), 2u);
  EXPECT_EQ(model["diagrams"][1]["choice"], "sine");
  // The sine choice's force block is another block type: its own diagram is drawn.
  EXPECT_NE(block_named(model["diagrams"][0], "force")["type"],
            block_named(model["diagrams"][1], "force")["type"]);
}

TEST(Report, ThePageInlinesEverythingAndNoTextCanCloseItsScripts) {
  const std::string out = run_folder("report_html");
  // A column name that would end the data's <script> element if it were copied as it is,
  // and bytes that are not UTF-8.
  std::string csv = test::read_file(out + "/signals.csv");
  csv.replace(0, csv.find(','), "</script><script>alert(1)</script>\xff\xfe");
  write(out + "/signals.csv", csv);
  const std::string html = report_html(report_model(out, {}));
  EXPECT_EQ(count(html, "</script>"), 3u);  // the data, uPlot, the page's script
  EXPECT_EQ(count(html, "<script"), 3u);
  EXPECT_EQ(html.find("alert(1)</script>"), std::string::npos);
  EXPECT_NE(html.find("\\u003c/script>\\u003cscript>alert(1)"), std::string::npos);
  EXPECT_NE(html.find("default-src 'none'"), std::string::npos);  // no request is allowed
  EXPECT_EQ(html.find("src=\"http"), std::string::npos);
  EXPECT_EQ(html.find("href=\"http"), std::string::npos);
  EXPECT_NE(html.find("uPlot"), std::string::npos);
}

TEST(Report, ALargeDiagramIsListedNotDrawnAndTooMuchDataIsRefused) {
  const std::string out = run_folder("report_limits");
  ReportOptions options;
  options.max_drawn_blocks = 2;
  const Json model = report_model(out, options);
  EXPECT_TRUE(model["diagrams"][0]["svg"].is_null());
  EXPECT_NE(model["diagrams"][0]["not_drawn"].get<std::string>().find("3 blocks, more than the 2"),
            std::string::npos);
  ReportOptions small;
  small.max_data_bytes = 1000;
  try {
    report_model(out, small);
    FAIL() << "expected the data limit";
  } catch (const DiagramError& e) {
    EXPECT_NE(std::string(e.what()).find("more than 1000 bytes"), std::string::npos) << e.what();
  }
}

// Each bad folder: exit code 2, a message naming what is wrong, no report.html.
struct BadFolder {
  std::string name;
  std::string expected;
  void (*spoil)(const std::string& dir);
};

TEST(Report, BadFoldersAreRefusedWithTheirFileNamedAndThePreviousReportKept) {
  const std::vector<BadFolder> cases = {
      {"malformed_run", "run.json",
       [](const std::string& d) { write(d + "/run.json", "{\"diagram\": "); }},
      {"run_not_object", "expected a JSON object",
       [](const std::string& d) { write(d + "/run.json", "[1, 2]"); }},
      {"run_is_a_folder", "is a directory",
       [](const std::string& d) {
         fs::remove(d + "/run.json");
         fs::create_directory(d + "/run.json");
       }},
      {"no_signals", "no run.json and signals.csv",
       [](const std::string& d) { fs::remove(d + "/signals.csv"); }},
      {"signals_fifo", "signals.csv",
       [](const std::string& d) {
         fs::remove(d + "/signals.csv");
         ASSERT_EQ(mkfifo((d + "/signals.csv").c_str(), 0600), 0);
       }},
      {"diagram_gone", "give the diagram with --diagram FILE",
       [](const std::string& d) {
         Json run = Json::parse(test::read_file(d + "/run.json"));
         run["diagram"] = d + "/nowhere.json";
         write(d + "/run.json", run.dump());
       }},
      {"diagram_not_string", "/diagram: expected the diagram's file name",
       [](const std::string& d) {
         Json run = Json::parse(test::read_file(d + "/run.json"));
         run["diagram"] = 7;
         write(d + "/run.json", run.dump());
       }},
      {"comparison_escapes", "is not a folder name",
       [](const std::string& d) { write(d + "/comparison.json", "{\"../x\": {}}"); }},
      {"comparison_empty", "no choice's run",
       [](const std::string& d) { write(d + "/comparison.json", "{}"); }},
      {"variants_not_object", "run.json: /variants: expected an object",
       [](const std::string& d) {
         Json run = Json::parse(test::read_file(d + "/run.json"));
         run["variants"] = nullptr;
         write(d + "/run.json", run.dump());
       }},
      {"sweep_half", "summary.json without sweep.json and cases.csv",
       [](const std::string& d) { write(d + "/summary.json", "{\"diagram\": \"x.json\"}"); }},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    const std::string out = run_folder("report_bad_" + c.name);
    ASSERT_EQ(test::run_flotilla("report " + out).exit_code, 0);
    const std::string before = test::read_file(out + "/report.html");
    c.spoil(out);
    const auto r = test::run_flotilla("report " + out);
    EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
    EXPECT_EQ(test::read_file(out + "/report.html"), before);
  }
}

TEST(Report, PathsThatAreNoRunFolderAreRefused) {
  const std::string dir = test::temp_dir("report_paths");
  auto r = test::run_flotilla("report " + dir + "/missing");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("is not a folder (it does not exist)"), std::string::npos) << r.err;
  write(dir + "/file", "x");
  r = test::run_flotilla("report " + dir + "/file");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("is not a folder (it is a file)"), std::string::npos) << r.err;
  r = test::run_flotilla("report " + dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("not a folder that flotilla run, compare or sweep wrote"), std::string::npos)
      << r.err;
  r = test::run_flotilla("report");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("dir is required"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir + "/report.html"));
}

TEST(Report, TheDiagramOptionFindsAMovedDiagramAndAPartialRunIsReported) {
  const std::string out = run_folder("report_partial");
  fs::rename(out + "/run.json", out + "/run.json.partial");
  fs::rename(out + "/signals.csv", out + "/signals.csv.partial");
  // The folder's diagram moved: --diagram names where it is now.
  Json run = Json::parse(test::read_file(out + "/run.json.partial"));
  run["diagram"] = out + "/moved_away.json";
  write(out + "/run.json.partial", run.dump());
  EXPECT_THROW(report_model(out, {}), DiagramError);
  ReportOptions options;
  options.diagram = msd();
  const Json model = report_model(out, options);
  EXPECT_TRUE(model["runs"][0]["partial"].get<bool>());
  EXPECT_EQ(model["diagrams"][0]["file"], msd());
  EXPECT_EQ(model["diagrams"][0]["blocks"].size(), 3u);
}

TEST(Report, TheDiagramIsLoadedWithTheRunsParameters) {
  const std::string dir = test::temp_dir("report_parameters");
  write(dir + "/cond.json", R"json({"name": "cond", "parameters": {"mu": 1},
    "blocks": [{"name": "c", "type": "Constant", "params": {"value": "=mu"}}],
    "connections": [], "log": {"y": "c.y"}, "solver": {"t_final": 1},
    "conditions": [{"name": "mu_positive", "expression": "=mu", "must_be": "> 0"}]})json");
  const auto r =
      test::run_flotilla("run " + dir + "/cond.json --param mu=-1 --out " + dir + "/out --report");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Json model = report_model(dir + "/out", {});
  const Json& condition = model["diagrams"][0]["conditions"][0];
  EXPECT_EQ(condition["name"], "mu_positive");
  EXPECT_EQ(condition["value"], -1.0);  // the run's --param, not the file's default
  EXPECT_FALSE(condition["holds"].get<bool>());
}

TEST(Report, AFailedRunIsReportedFromItsPartialFilesNotFromTheOlderCompleteOnes) {
  const std::string out = test::temp_dir("report_failed_run");
  const std::string diagram = test::source_dir() + "/diagrams/examples/van_der_pol_fcn.json";
  ASSERT_EQ(test::run_flotilla("run " + diagram + " --out " + out).exit_code, 0);
  const auto r = test::run_flotilla("run " + diagram + " --solver rk4 --rk4-step 0.1 --out " + out +
                                    " --report");
  ASSERT_EQ(r.exit_code, 2) << r.out << r.err;  // the rk4 run diverges
  EXPECT_NE(r.out.find("report.html"), std::string::npos) << r.out;
  const Json model = report_model(out, {});
  EXPECT_TRUE(model["runs"][0]["partial"].get<bool>());
  EXPECT_TRUE(model["runs"][0]["superseded"].get<bool>());
  EXPECT_EQ(model["runs"][0]["run"]["status"], "failed");
  EXPECT_EQ(model["runs"][0]["csv"], test::read_file(out + "/signals.csv.partial"));
}

TEST(Graph, ABlocksLabelIsItsNameOverItsType) {
  const auto r = test::run_flotilla("graph " + msd());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // DOT's own line break, not an escaped backslash.
  EXPECT_NE(r.out.find("\"force\" [label=\"force\\nStep\""), std::string::npos) << r.out;
}

}  // namespace
}  // namespace flotilla::report_test
