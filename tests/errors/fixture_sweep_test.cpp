// Every file under tests/data/bad/ is rejected with a flotilla::Error naming the file,
// in-process and by `flotilla check` (exit code 2, "flotilla: error:" on stderr), in a
// message of at most 2000 bytes with its control characters and invalid UTF-8 escaped;
// every file under tests/data/good/ loads.
#include <map>

#include "tests/errors/error_test_support.hpp"

namespace flotilla::error_tests::fixture_sweep_test {
namespace {

// Fixtures whose message is known to fall short, each with its BUG test (skipped).
// `error_type`: a flotilla::Error is thrown; `names_file`: the message names the file loaded.
struct KnownBug {
  bool error_type = true;
  bool names_file = true;
};
const std::map<std::string, KnownBug>& known_bugs() {
  static const std::map<std::string, KnownBug> bugs = {};
  return bugs;
}

KnownBug expectations(const std::string& path) {
  const std::string relative = fs::relative(path, bad("")).generic_string();
  auto it = known_bugs().find(relative);
  return it == known_bugs().end() ? KnownBug{} : it->second;
}

TEST(ErrorsFixtures, ThereAreBadFixtures) {
  EXPECT_GE(bad_fixtures().size(), 60u);
}

TEST(ErrorsFixtures, EveryBadFixtureIsRejectedWithAFlotillaErrorNamingTheFile) {
  for (const auto& path : bad_fixtures()) {
    SCOPED_TRACE(path);
    const KnownBug expected = expectations(path);
    try {
      load_diagram(path);
      ADD_FAILURE() << path << " loaded";
    } catch (const Error& e) {
      if (expected.names_file) {
        EXPECT_TRUE(Mentions(e.what(), {path}));
      }
      EXPECT_TRUE(CleanMessage(e.what()));
    } catch (const std::exception& e) {
      if (expected.error_type) {
        ADD_FAILURE() << "not a flotilla::Error: " << e.what();
      }
    }
  }
}

TEST(ErrorsFixtures, EveryGoodFixtureLoads) {
  int n = 0;
  for (const auto& entry : fs::directory_iterator(good(""))) {
    if (!entry.is_regular_file() || entry.path().extension() != ".json") continue;
    ++n;
    EXPECT_NO_THROW(load_diagram(entry.path().string())) << entry.path();
  }
  EXPECT_GE(n, 4);
}

TEST(CliFixtures, CheckExitsWithCode2OnEveryBadFixture) {
  TempDir dir("cli-fixtures");
  for (const auto& path : bad_fixtures()) {
    SCOPED_TRACE(path);
    const KnownBug expected = expectations(path);
    const CommandResult r = run_flotilla({"check", path}, dir);
    ASSERT_TRUE(r.exited) << r.describe();
    EXPECT_EQ(r.exit_code, 2) << r.describe();
    if (expected.error_type) {
      EXPECT_EQ(r.err.rfind("flotilla: error: ", 0), 0u) << r.describe();
    }
    if (expected.names_file) {
      EXPECT_TRUE(Mentions(r.err, {path}));
    }
    EXPECT_TRUE(CleanMessage(r.err));
    EXPECT_TRUE(r.out.empty()) << r.describe();
  }
}

TEST(CliFixtures, GraphExitsWithCode2OnABadFixture) {
  TempDir dir("cli-graph");
  const auto path = bad("wiring/algebraic_loop.json");
  const CommandResult r = run_flotilla({"graph", path}, dir);
  ASSERT_TRUE(r.exited) << r.describe();
  EXPECT_EQ(r.exit_code, 2) << r.describe();
  EXPECT_TRUE(Mentions(r.err, {"flotilla: error: ", path, "algebraic loop"}));
}

}  // namespace
}  // namespace flotilla::error_tests::fixture_sweep_test
