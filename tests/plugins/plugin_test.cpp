// Plugins through the command line: a diagram's "plugins", --plugin and
// FLOTILLA_PLUGIN_PATH load the test plugins (tests/plugins/CMakeLists.txt); the lag they
// register is checked against its closed form; every plugin the loader must refuse exits
// with code 2 and a message naming the file and why. FLOTILLA_PATH finds subsystem files,
// included files and diagrams.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "framework/engine/version.hpp"
#include "tests/errors/error_test_support.hpp"
#include "tests/support/test_support.hpp"

namespace flotilla::plugin_tests::plugin_test {
namespace {

namespace fs = std::filesystem;
using error_tests::Mentions;
using error_tests::TempDir;
using error_tests::write_file;
using test::CommandResult;

std::string plugin(const std::string& name) {
  return std::string(FLOTILLA_TEST_PLUGIN_DIR) + "/libflotilla_test_" + name + ".so";
}

// K = 1.5, T = 0.5 on a constant u = 2: y(t) = 3 (1 - exp(-2 t)).
std::string lag_diagram(const std::string& plugins_json, const std::string& type = "PluginLag") {
  return R"({
  "plugins": )" +
         plugins_json +
         R"(,
  "blocks": [
    {"name": "u", "type": "Constant", "params": {"value": 2.0}},
    {"name": "lag", "type": ")" +
         type + R"(", "params": {"gain": 1.5, "time_constant": 0.5}}
  ],
  "connections": [{"from": "u.y", "to": "lag.u"}],
  "log": {"y": "lag.y"},
  "solver": {"rtol": 1e-10, "atol": 1e-12, "t_final": 2.0, "output_interval": 0.1}
})";
}

::testing::AssertionResult ExitedWith2(const CommandResult& r,
                                       std::initializer_list<std::string> fragments) {
  if (r.signalled || r.exit_code != 2)
    return ::testing::AssertionFailure() << "expected exit code 2, got " << r.exit_code << "\n"
                                         << r.err;
  if (r.err.rfind("flotilla: error: ", 0) != 0)
    return ::testing::AssertionFailure() << "no 'flotilla: error: ' line:\n" << r.err;
  return Mentions(r.err, fragments);
}

class Plugins : public ::testing::Test {
 protected:
  // Runs `flotilla run <diagram> --out <dir>/out` with `environment`.
  CommandResult run(const fs::path& diagram, const std::string& environment = "",
                    const std::string& options = "") {
    return test::run_flotilla(
        "run '" + diagram.string() + "' --out '" + (dir_.path() / "out").string() + "' " + options,
        environment);
  }
  // The lag's log against y(t) = 3 (1 - exp(-2 t)), to 1e-8.
  void expect_lag_closed_form() {
    const test::Csv csv = test::read_csv((dir_.path() / "out" / "signals.csv").string());
    ASSERT_EQ(csv.rows(), 21u);
    for (std::size_t i = 0; i < csv.rows(); ++i) {
      const double t = csv.at("time")[i];
      EXPECT_NEAR(csv.at("y")[i], 3.0 * (1.0 - std::exp(-2.0 * t)), 1e-8) << "t = " << t;
    }
  }
  // A copy of test plugin `name` at <dir>/<relative>.
  fs::path copy_plugin(const std::string& name, const std::string& relative) {
    const fs::path target = dir_.path() / relative;
    fs::create_directories(target.parent_path());
    fs::copy_file(plugin(name), target, fs::copy_options::overwrite_existing);
    return target;
  }

  TempDir dir_{"plugins"};
};

TEST_F(Plugins, ADiagramLoadsItsPluginRelativeToItsFolderAndRunsItsBlock) {
  copy_plugin("plugin", "plugins/liblag.so");
  write_file(dir_.path() / "lag.json", lag_diagram(R"(["plugins/liblag.so"])"));
  const CommandResult r = run(dir_.path() / "lag.json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_lag_closed_form();
  // run.json names the plugin and the Flotilla it was built against.
  const Json report = Json::parse(test::read_file((dir_.path() / "out" / "run.json").string()));
  EXPECT_EQ(report.at("flotilla_version"), kFlotillaVersion);
  ASSERT_EQ(report.at("plugins").size(), 1u);
  EXPECT_EQ(report["plugins"][0].at("file"),
            fs::canonical(dir_.path() / "plugins" / "liblag.so").string());
  EXPECT_EQ(report["plugins"][0].at("built_against"), kFlotillaVersion);
  EXPECT_EQ(report["plugins"][0].at("types"), Json::array({"PluginLag"}));
}

TEST_F(Plugins, AnUnfoundPluginIsSearchedInFlotillaPluginPath) {
  copy_plugin("plugin", "library/liblag.so");
  write_file(dir_.path() / "lag.json", lag_diagram(R"(["liblag.so"])"));
  const std::string library = (dir_.path() / "library").string();
  const CommandResult found =
      run(dir_.path() / "lag.json", "FLOTILLA_PLUGIN_PATH=/nonexistent::" + library);
  ASSERT_EQ(found.exit_code, 0) << found.err;
  expect_lag_closed_form();
  EXPECT_TRUE(
      ExitedWith2(run(dir_.path() / "lag.json"),
                  {"lag.json: /plugins/0: ", "plugin 'liblag.so' not found",
                   "looked in " + dir_.path().string(), "FLOTILLA_PLUGIN_PATH is not set"}));
  EXPECT_TRUE(
      ExitedWith2(run(dir_.path() / "lag.json", "FLOTILLA_PLUGIN_PATH=/nonexistent"),
                  {"plugin 'liblag.so' not found", "then in FLOTILLA_PLUGIN_PATH: /nonexistent"}));
}

TEST_F(Plugins, TheCommandLineLoadsAPluginAndListsItsTypesWithTheirOrigin) {
  const CommandResult r =
      test::run_flotilla("--plugin '" + plugin("plugin") + "' blocks PluginLag");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(Mentions(r.out, {"PluginLag  [test]  T x' = K u - x",
                               "from plugin " + fs::canonical(plugin("plugin")).string(),
                               "param time_constant : number (required)"}));
  // After the command too, and a built-in type shows no origin.
  const CommandResult gain = test::run_flotilla("blocks Gain --plugin '" + plugin("plugin") + "'");
  ASSERT_EQ(gain.exit_code, 0) << gain.err;
  EXPECT_EQ(gain.out.find("from plugin"), std::string::npos) << gain.out;
  // A diagram that uses the type but does not name the plugin runs with --plugin.
  write_file(dir_.path() / "lag.json", lag_diagram("[]"));
  const CommandResult ran =
      run(dir_.path() / "lag.json", "", "--plugin '" + plugin("plugin") + "'");
  ASSERT_EQ(ran.exit_code, 0) << ran.err;
  expect_lag_closed_form();
  // Without it, the type is unknown.
  EXPECT_TRUE(ExitedWith2(run(dir_.path() / "lag.json"),
                          {"/blocks/1/type: ", "unknown block type 'PluginLag'"}));
}

TEST_F(Plugins, ThePluginNamedTwiceIsLoadedOnce) {
  copy_plugin("plugin", "liblag.so");
  write_file(dir_.path() / "lag.json", lag_diagram(R"(["liblag.so", "./liblag.so"])"));
  const CommandResult r =
      run(dir_.path() / "lag.json", "", "--plugin '" + (dir_.path() / "liblag.so").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_lag_closed_form();
}

TEST_F(Plugins, StaticRegistrationsInsideAPluginAreItsTypes) {
  const CommandResult r =
      test::run_flotilla("blocks PluginStaticLag --plugin '" + plugin("plugin_static") + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(Mentions(r.out, {"from plugin " + fs::canonical(plugin("plugin_static")).string()}));
}

TEST_F(Plugins, APluginBuiltAgainstAnotherAbiIsRefusedNamingBothVersions) {
  const std::string abi = std::to_string(FLOTILLA_PLUGIN_ABI_VERSION);
  const std::string other = std::to_string(FLOTILLA_PLUGIN_ABI_VERSION + 1);
  EXPECT_TRUE(ExitedWith2(
      test::run_flotilla("--plugin '" + plugin("plugin_other_abi") + "' blocks"),
      {"--plugin: plugin '" + plugin("plugin_other_abi") + "' was built against Flotilla " +
       kFlotillaVersion + " (plugin ABI " + other + "); this flotilla is " + kFlotillaVersion +
       " (plugin ABI " + abi + "): rebuild the plugin"}));
  copy_plugin("plugin_other_abi", "liblag.so");
  write_file(dir_.path() / "lag.json", lag_diagram(R"(["liblag.so"])"));
  EXPECT_TRUE(ExitedWith2(run(dir_.path() / "lag.json"),
                          {"lag.json: /plugins/0: ", "(plugin ABI " + other + ")"}));
}

TEST_F(Plugins, ATypeNameOfABuiltInOrOfAnotherPluginIsRefused) {
  EXPECT_TRUE(
      ExitedWith2(test::run_flotilla("--plugin '" + plugin("plugin_clash_builtin") + "' blocks"),
                  {"libflotilla_test_plugin_clash_builtin.so' registers block type 'Gain', which "
                   "is built in"}));
  EXPECT_TRUE(ExitedWith2(
      test::run_flotilla("--plugin '" + plugin("plugin") + "' --plugin '" +
                         plugin("plugin_clash_plugin") + "' blocks"),
      {"libflotilla_test_plugin_clash_plugin.so' registers block type 'PluginLag', which plugin '" +
       fs::canonical(plugin("plugin")).string() + "' registered already"}));
  // The same two through a diagram's list: the second entry is the one located.
  write_file(dir_.path() / "lag.json", lag_diagram("[\"" + plugin("plugin") + "\", \"" +
                                                   plugin("plugin_clash_plugin") + "\"]"));
  EXPECT_TRUE(ExitedWith2(run(dir_.path() / "lag.json"), {"lag.json: /plugins/1: "}));
}

TEST_F(Plugins, WhatIsNoPluginIsRefusedSayingWhat) {
  const auto refused = [&](const std::string& path, std::initializer_list<std::string> fragments) {
    return ExitedWith2(test::run_flotilla("--plugin '" + path + "' blocks"), fragments);
  };
  EXPECT_TRUE(
      refused(plugin("not_a_plugin"),
              {"is not a Flotilla plugin: it does not export flotilla_plugin_abi_version"}));
  EXPECT_TRUE(refused(plugin("plugin_throws"),
                      {"its entry point failed: the test plugin refuses to register"}));
  write_file(dir_.path() / "text.so", "not a shared library\n");
  EXPECT_TRUE(refused((dir_.path() / "text.so").string(),
                      {"text.so' cannot be opened as a shared library: "}));
  write_file(dir_.path() / "empty.so", "");
  EXPECT_TRUE(
      refused((dir_.path() / "empty.so").string(), {"cannot be opened as a shared library"}));
  EXPECT_TRUE(refused(dir_.path().string(), {"is a directory (expected a shared library)"}));
  EXPECT_TRUE(
      refused("/dev/null", {"'/dev/null' is a character device (expected a shared library)"}));
  EXPECT_TRUE(refused((dir_.path() / "missing.so").string(),
                      {"missing.so' not found: looked at that path"}));
  EXPECT_TRUE(refused("", {"an empty plugin file name"}));
}

TEST_F(Plugins, ADiagramsPluginsListIsChecked) {
  for (const auto& [plugins, fragments] :
       std::vector<std::pair<std::string, std::vector<std::string>>>{
           {R"("liblag.so")", {"lag.json: /plugins: ", "expected an array"}},
           {R"([3])", {"lag.json: /plugins/0: ", "expected a plugin file name, got a number"}},
           {R"([""])", {"lag.json: /plugins/0: ", "an empty plugin file name"}},
           {R"(["missing.so"])", {"lag.json: /plugins/0: ", "plugin 'missing.so' not found"}},
       }) {
    write_file(dir_.path() / "lag.json", lag_diagram(plugins));
    const CommandResult r = run(dir_.path() / "lag.json");
    EXPECT_EQ(r.exit_code, 2) << plugins << "\n" << r.err;
    for (const auto& f : fragments)
      EXPECT_NE(r.err.find(f), std::string::npos) << plugins << "\n" << r.err;
  }
}

TEST_F(Plugins, VersionIsPrinted) {
  const CommandResult r = test::run_flotilla("--version");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // The allocator it names is tested with the programs' allocator (tests/allocator/).
  const std::string start = std::string("flotilla ") + kFlotillaVersion + " (plugin ABI " +
                            std::to_string(FLOTILLA_PLUGIN_ABI_VERSION) + "; allocator: ";
  EXPECT_EQ(r.out.substr(0, start.size()), start) << r.out;
  EXPECT_TRUE(r.out.ends_with(")\n")) << r.out;
}

// FLOTILLA_PATH: a library of subsystems (and included files, and diagrams) elsewhere.
class SearchPath : public Plugins {
 protected:
  void SetUp() override {
    write_file(dir_.path() / "library" / "lag.json", R"({
  "parameters": {"T": 0.5},
  "blocks": [
    {"name": "u", "type": "Inport"},
    {"name": "integral", "type": "Integrator", "params": {"initial_condition": 0.0}},
    {"name": "error", "type": "Sum", "params": {"signs": "+-"}},
    {"name": "rate", "type": "Gain", "params": {"gain": "=1/T"}},
    {"name": "y", "type": "Outport"}
  ],
  "connections": [
    {"from": "u", "to": "error.u1"},
    {"from": "integral.y", "to": ["error.u2", "y"]},
    {"from": "error.y", "to": "rate.u"},
    {"from": "rate.y", "to": "integral.u"}
  ]
})");
    write_file(dir_.path() / "library" / "time_constant.json", "0.5");
    // u = 3, T = 0.5: y(t) = 3 (1 - exp(-2 t)), the plugin lag's closed form.
    write_file(dir_.path() / "project" / "top.json", R"({
  "parameters": {"T": {"$include": "time_constant.json"}},
  "blocks": [
    {"name": "u", "type": "Constant", "params": {"value": 3.0}},
    {"name": "lag", "subsystem": "lag.json", "params": {"T": "=T"}}
  ],
  "connections": [{"from": "u.y", "to": "lag.u"}],
  "log": {"y": "lag.y"},
  "solver": {"rtol": 1e-10, "atol": 1e-12, "t_final": 2.0, "output_interval": 0.1}
})");
  }
  std::string library() const { return "FLOTILLA_PATH=" + (dir_.path() / "library").string(); }
};

TEST_F(SearchPath, SubsystemAndIncludedFilesAreFoundInFlotillaPath) {
  const CommandResult r = run(dir_.path() / "project" / "top.json", library());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_lag_closed_form();
}

TEST_F(SearchPath, AFileNextToTheIncludingOneComesFirst) {
  // A local time constant of 0.25: y(2) = 3 (1 - exp(-8)), not the library's 3 (1 - exp(-4)).
  write_file(dir_.path() / "project" / "time_constant.json", "0.25");
  const CommandResult r = run(dir_.path() / "project" / "top.json", library());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NEAR(test::read_csv((dir_.path() / "out" / "signals.csv").string()).at("y").back(),
              3.0 * (1.0 - std::exp(-8.0)), 1e-8);
}

TEST_F(SearchPath, AFileFoundNowhereSaysWhereItWasLookedFor) {
  EXPECT_TRUE(ExitedWith2(
      run(dir_.path() / "project" / "top.json", "FLOTILLA_PATH=/nonexistent"),
      {"top.json: /parameters/T/$include: ", "'time_constant.json' does not exist: looked in " +
                                                 (dir_.path() / "project").string() +
                                                 ", then in FLOTILLA_PATH: /nonexistent"}));
  write_file(dir_.path() / "project" / "time_constant.json", "0.5");
  EXPECT_TRUE(ExitedWith2(
      run(dir_.path() / "project" / "top.json", "FLOTILLA_PATH=/nonexistent"),
      {"top.json: /blocks/1/subsystem: ", "'lag.json' does not exist: looked in " +
                                              (dir_.path() / "project").string() +
                                              ", then in FLOTILLA_PATH: /nonexistent"}));
  // Without FLOTILLA_PATH, the message of a missing file, as before.
  EXPECT_TRUE(ExitedWith2(run(dir_.path() / "project" / "top.json"),
                          {"/blocks/1/subsystem: ",
                           "lag.json: cannot read the subsystem file: the path does not exist"}));
}

TEST_F(SearchPath, TheDiagramACommandNamesIsFoundInFlotillaPath) {
  fs::copy_file(dir_.path() / "project" / "top.json",
                dir_.path() / "library" / "top_in_library.json");
  const CommandResult r = run("top_in_library.json", library());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_lag_closed_form();
}

}  // namespace
}  // namespace flotilla::plugin_tests::plugin_test
