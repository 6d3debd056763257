// Failures that say why (issue 12, class 7): names in messages are escaped and shortened
// (framework/engine/message_text.hpp), output paths that are not folders are named with
// their option, a bad solver override is blamed on its option, and the sweep names its
// diagram once. Every case ends with exit code 2 and a message naming the file and JSON
// path (or the option). The big inputs (a 200,000-block loop, 100 kB names) are written
// here into a temporary folder, and run under timeout and /usr/bin/time (peak memory).
#include "framework/engine/message_text.hpp"
#include "tests/errors/error_test_support.hpp"

namespace flotilla::error_tests::messages_test {
namespace {

constexpr long kMaxPeakKilobytes = 1024 * 1024 * kSanitizerFactor;  // 1 GB

::testing::AssertionResult FlotillaError(const CommandResult& r,
                                         std::initializer_list<std::string> fragments) {
  if (!r.exited || r.exit_code != 2)
    return ::testing::AssertionFailure() << "expected exit code 2, got " << r.describe();
  if (r.err.rfind("flotilla: error: ", 0) != 0)
    return ::testing::AssertionFailure() << "stderr does not start with 'flotilla: error: ':\n"
                                         << r.err.substr(0, 2000);
  if (auto clean = CleanMessage(r.err); !clean) return clean;
  return Mentions(r.err, fragments);
}

std::string gain(const std::string& name) {
  return "{\"name\": \"" + name + "\", \"type\": \"Gain\", \"params\": {\"gain\": 1}}";
}

// --- the text functions ------------------------------------------------------------------

TEST(MessageText, EscapesControlCharactersInvalidUtf8AndOverrides) {
  EXPECT_EQ(escaped("a\x1b[31mb"), "a\\x1b[31mb");
  EXPECT_EQ(escaped("line\nbreak\ttab\rret"), "line\\nbreak\\ttab\\rret");
  EXPECT_EQ(escaped(std::string("nul\0x", 5)), "nul\\x00x");
  EXPECT_EQ(escaped("del\x7f"), "del\\x7f");
  EXPECT_EQ(escaped("caf\xff\xfe"), "caf\\xff\\xfe");
  EXPECT_EQ(escaped("\xc3"), "\\xc3");                    // truncated sequence
  EXPECT_EQ(escaped("\xc0\xaf"), "\\xc0\\xaf");           // overlong '/'
  EXPECT_EQ(escaped("\xed\xa0\x80"), "\\xed\\xa0\\x80");  // a surrogate
  EXPECT_EQ(escaped("abc\xe2\x80\xae"
                    "def"),
            "abc\\u202edef");                 // right-to-left override
  EXPECT_EQ(escaped("\xc2\x85"), "\\u0085");  // a C1 control
  EXPECT_EQ(escaped("caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x9a\xa2"),
            "caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x9a\xa2");  // valid UTF-8 stays
  EXPECT_EQ(escaped("a\\b"), "a\\b");
  EXPECT_EQ(escaped(escaped("x\x1b\n\xff")), escaped("x\x1b\n\xff"));  // idempotent
}

TEST(MessageText, ShortensALongNameToItsStartAndLength) {
  EXPECT_EQ(shown(std::string(200, 'a')), std::string(200, 'a'));
  const std::string s = shown(std::string(100000, 'a'));
  EXPECT_EQ(s, std::string(kShownNameStart, 'a') + "... (100000 bytes)");
  // Not cut inside a UTF-8 character.
  std::string accents;
  for (int i = 0; i < 150; ++i) accents += "\xc3\xa9";
  EXPECT_TRUE(CleanMessage(shown("x" + accents)));
}

TEST(MessageText, ShortensALongListWithTheCountLeftOut) {
  std::vector<std::string> names;
  for (int i = 0; i < 200000; ++i) names.push_back("block" + std::to_string(i));
  const std::string list = shown_list(names);
  EXPECT_LT(list.size(), kMaxListBytes + 100);
  EXPECT_EQ(list.rfind("block0, block1, ", 0), 0u) << list;
  EXPECT_NE(list.find(" more"), std::string::npos);
  const auto and_pos = list.find("... and ");
  ASSERT_NE(and_pos, std::string::npos) << list;
  const long shown_count = static_cast<long>(count_of(list.substr(0, and_pos), ", ")) + 1;
  EXPECT_EQ(list.substr(and_pos), "... and " + std::to_string(200000 - shown_count) + " more");
  EXPECT_EQ(shown_list({}), "none");
  EXPECT_EQ(shown_list({"a", "b\n"}), "a, b\\n");
}

TEST(MessageText, MessagesKeepTheirContinuationLinesAndShortenLongWords) {
  EXPECT_EQ(message_text("a: b\n  in subsystem instance 'v'"), "a: b\n  in subsystem instance 'v'");
  EXPECT_EQ(message_text("forged\nflotilla: error: x"), "forged\\nflotilla: error: x");
  const std::string long_word = message_text("name '" + std::string(50000, 'z') + "' is bad");
  EXPECT_LT(long_word.size(), 200u) << long_word;
  EXPECT_NE(long_word.find("... (50002 bytes) is bad"), std::string::npos) << long_word;
  // An Error's message is escaped whatever made it.
  EXPECT_TRUE(CleanMessage(Error("bad \x1b[2J name \xff").what()));
  EXPECT_TRUE(CleanMessage(DiagramError(SourceLocation{"f\n.json", "/k\x07"}, "m\x1b").what()));
}

TEST(MessageText, BoundsAWholeMessage) {
  std::string big;
  for (int i = 0; i < 100000; ++i) big += "word" + std::to_string(i) + " ";
  const std::string b = bounded_message(big, 2000);
  EXPECT_LE(b.size(), 2000u);
  EXPECT_NE(b.find("(the message, " + std::to_string(big.size()) + " bytes, is shortened)"),
            std::string::npos);
  EXPECT_EQ(bounded_message("short"), "short");
}

// --- (c) names in messages: fixtures and generated inputs ----------------------------------

TEST(MessagesFixtures, ShowTheirNamesEscapedAndShortened) {
  struct Case {
    const char* file;
    std::vector<std::string> fragments;
  };
  const std::vector<Case> cases = {
      {"block_name_escape_sequence.json", {"/blocks/0/name", "'red\\x1b[31m'"}},
      {"block_name_line_break.json", {"/blocks/0/name", "'a\\nflotilla: error: forged line'"}},
      {"block_name_bidi_override.json", {"/blocks/0/name", "'abc\\u202edef'"}},
      {"connection_block_with_bell.json", {"/connections/0", "unknown block 'g\\x07'"}},
      {"type_with_clear_screen.json", {"/blocks/0", "unknown block type 'Gain\\x1b[2J'"}},
      {"parameter_name_with_nul.json", {"/parameters/k\\x00x", "'k\\x00x'"}},
      {"block_name_300_bytes.json",
       {"/blocks/0/name",
        "block name '" + std::string(kShownNameStart, 'n') + "... (300 bytes)' must be",
        "at most 256 in all"}},
      {"algebraic_loop_of_40_long_names.json",
       {"algebraic loop: stage_00_of_a_long_chain", " more", "(40 connections)"}},
      {"invalid_utf8_in_name.json", {"\\xff"}},
  };
  for (const Case& c : cases) {
    const std::string path = bad(std::string("messages/") + c.file);
    SCOPED_TRACE(path);
    const std::string message = load_error(path);
    EXPECT_TRUE(Mentions(message, {path}));
    for (const std::string& f : c.fragments) EXPECT_TRUE(Mentions(message, {f}));
    EXPECT_TRUE(CleanMessage(message, 1500));
  }
}

class BigNames : public ::testing::Test {
 protected:
  // `flotilla check` on `text` written to the temporary folder: exit code 2, a clean
  // message of under 2000 bytes naming the file and every fragment, under the memory bound.
  void expect_short_error(const std::string& name, const std::string& text,
                          std::initializer_list<std::string> fragments,
                          std::vector<std::string> extra = {}) {
    const std::string path = dir_.file(name);
    write_file(path, text);
    std::vector<std::string> args = {"check", path};
    args.insert(args.end(), extra.begin(), extra.end());
    const BoundedRun r = run_bounded(args, dir_, 300);
    EXPECT_TRUE(FlotillaError(r.result, {path}));
    EXPECT_TRUE(Mentions(r.result.err, fragments));
    EXPECT_GT(r.peak_kilobytes, 0);
    EXPECT_LT(r.peak_kilobytes, kMaxPeakKilobytes);
  }
  const std::string long_name_ = std::string(100000, 'q');
  const std::string shortened_ = std::string(kShownNameStart, 'q') + "... (100000 bytes)";
  TempDir dir_{"messages"};
};

TEST_F(BigNames, AlgebraicLoopOf200000Blocks) {
  constexpr int kBlocks = 200000;
  std::string blocks, connections;
  blocks.reserve(kBlocks * 70);
  connections.reserve(kBlocks * 50);
  for (int i = 0; i < kBlocks; ++i) {
    blocks += (i ? ",\n" : "") + gain("g" + std::to_string(i));
    connections += std::string(i ? ",\n" : "") + "{\"from\": \"g" + std::to_string(i) +
                   ".y\", \"to\": \"g" + std::to_string((i + 1) % kBlocks) + ".u\"}";
  }
  expect_short_error(
      "loop.json", "{\"blocks\": [" + blocks + "],\n\"connections\": [" + connections + "]}\n",
      {"algebraic loop: g0.y -> g1.u, g1.y -> g2.u, ", " more (200000 connections)"});
}

TEST_F(BigNames, LongBlockNameGivenTwice) {
  const std::string name(250, 'q');  // a name (at most 256) that is shown shortened
  expect_short_error(
      "twice.json", "{\"blocks\": [" + gain(name) + ", " + gain(name) + "]}",
      {"/blocks/1/name",
       "duplicate block name '" + std::string(kShownNameStart, 'q') + "... (250 bytes)'"});
}

TEST_F(BigNames, HundredKilobyteNameThatIsNotAName) {
  expect_short_error("invalid.json", "{\"blocks\": [" + gain(long_name_ + "-") + "]}",
                     {"/blocks/0/name", "block name '" + std::string(kShownNameStart, 'q') +
                                            "... (100001 bytes)' must be a letter"});
}

TEST_F(BigNames, HundredKilobyteUnknownBlockInAConnection) {
  expect_short_error("connection.json",
                     "{\"blocks\": [" + gain("g") + "], \"connections\": [{\"from\": \"" +
                         long_name_ + ".y\", \"to\": \"g.u\"}]}",
                     {"/connections/0", "unknown block '" + shortened_ + "' in '"});
}

TEST_F(BigNames, HundredKilobyteBlockTypeAndPort) {
  expect_short_error("type.json",
                     "{\"blocks\": [{\"name\": \"g\", \"type\": \"" + long_name_ + "\"}]}",
                     {"/blocks/0", "unknown block type '" + shortened_ + "'"});
  expect_short_error("port.json",
                     "{\"blocks\": [" + gain("g") + ", " + gain("h") +
                         "], \"connections\": [{\"from\": \"g." + long_name_ +
                         "\", \"to\": \"h.u\"}]}",
                     {"/connections/0", "has no output port '" + shortened_ + "'"});
}

TEST_F(BigNames, ManyParametersAndAHundredKilobyteParameterOnTheCommandLine) {
  std::string parameters;
  for (int i = 0; i < 50000; ++i) parameters += (i ? ", \"p" : "\"p") + std::to_string(i) + "\": 1";
  expect_short_error("parameters.json", "{\"parameters\": {" + parameters + "}, \"blocks\": []}",
                     {"--param", shortened_, " more"}, {"--param", long_name_ + "=1"});
}

// --- (a) output paths that are not folders -------------------------------------------------

class OutputPaths : public ::testing::Test {
 protected:
  void SetUp() override { write_file(file_, "not a folder\n"); }
  CommandResult command(std::vector<std::string> args) { return run_flotilla(args, dir_, 60); }
  std::string sweep_file() {
    write_file(dir_.file("d.json"), read_file(diagram_));
    write_file(dir_.file("sweep.json"), "{\"diagram\": \"d.json\"}\n");
    return dir_.file("sweep.json");
  }

  const std::string diagram_ = good("command_line.json");
  TempDir dir_{"messages-out"};
  const std::string file_ = dir_.file("results.csv");
};

TEST_F(OutputPaths, OutThatIsAFile) {
  const std::string sweep = sweep_file();
  for (const auto& args : std::vector<std::vector<std::string>>{
           {"run", diagram_, "--out", file_},
           {"compare", diagram_, "--variant", "input=step,sine", "--no-figures", "--out", file_},
           {"sweep", sweep, "--quiet", "--out", file_}}) {
    SCOPED_TRACE(args[0]);
    const CommandResult r = command(args);
    EXPECT_TRUE(FlotillaError(r, {"--out " + file_ + ": the path is a regular file",
                                  "(expected a folder to write into)"}));
    EXPECT_EQ(r.err.find("internal error"), std::string::npos);
    EXPECT_EQ(read_file(file_), "not a folder\n");
  }
}

TEST_F(OutputPaths, OutUnderAFile) {
  const std::string sweep = sweep_file();
  const std::string under = file_ + "/x";
  for (const auto& args : std::vector<std::vector<std::string>>{
           {"run", diagram_, "--out", under},
           {"compare", diagram_, "--variant", "input=step,sine", "--no-figures", "--out", under},
           {"sweep", sweep, "--quiet", "--out", under + "/y"}}) {
    SCOPED_TRACE(args[0]);
    EXPECT_TRUE(FlotillaError(
        command(args), {"--out " + under, file_ + " is a regular file", "expected a folder"}));
  }
}

TEST_F(OutputPaths, OutWhereTheFileSystemRefusesAFolder) {
  // We may run as root, for whom permissions do not refuse: /proc and /sys do.
  for (const auto& [out, why] : std::vector<std::pair<std::string, std::string>>{
           {"/proc/flotilla-out", "the folder /proc/flotilla-out cannot be made"},
           {"/sys/kernel", "the folder is not writable (Operation not permitted)"}}) {
    SCOPED_TRACE(out);
    EXPECT_TRUE(FlotillaError(command({"run", diagram_, "--out", out}),
                              {"--out " + out + ": " + why, "expected a folder"}));
    EXPECT_TRUE(FlotillaError(command({"sweep", sweep_file(), "--quiet", "--out", out}),
                              {"--out " + out, "expected a folder"}));
  }
  EXPECT_FALSE(fs::exists("/proc/flotilla-out"));
}

TEST_F(OutputPaths, OutThatIsAFolderOrNewStillRuns) {
  const CommandResult r = command({"run", diagram_, "--out", dir_.file("new/deeper")});
  EXPECT_EQ(r.exit_code, 0) << r.describe();
  EXPECT_TRUE(fs::exists(dir_.path() / "new" / "deeper" / "signals.csv"));
  // The check leaves nothing behind in an existing folder (the lock file is the run's).
  std::vector<std::string> left;
  for (const auto& e : fs::directory_iterator(dir_.path() / "new" / "deeper"))
    left.push_back(e.path().filename().string());
  std::sort(left.begin(), left.end());
  EXPECT_EQ(left, (std::vector<std::string>{".flotilla.lock", "run.json", "signals.csv"}));
}

TEST_F(OutputPaths, OutputFileThatIsAFolderOrUnderAFile) {
  EXPECT_TRUE(FlotillaError(
      command({"graph", diagram_, "-o", dir_.path().string()}),
      {"-o " + dir_.path().string() + ": the path is a folder", "expected a file to write"}));
  EXPECT_TRUE(FlotillaError(command({"graph", diagram_, "-o", file_ + "/g.dot"}),
                            {"-o " + file_ + "/g.dot", file_ + " is a regular file"}));
  EXPECT_TRUE(FlotillaError(command({"formation", "--vessels", "2", "--out", dir_.path().string()}),
                            {"--out " + dir_.path().string() + ": the path is a folder"}));
}

// --- (b) a bad solver override is the option's, (d) the sweep names its diagram once -------

TEST_F(OutputPaths, BadFinalTimeIsBlamedOnTheOptionInEveryCommand) {
  const std::string sweep = sweep_file();
  for (const std::string value : {"nan", "inf", "-1", "1e400", "", "abc", "-inf", "0"}) {
    for (const auto& base : std::vector<std::vector<std::string>>{
             {"run", diagram_, "--out", dir_.file("o")},
             {"compare", diagram_, "--variant", "input=step,sine", "--no-figures", "--out",
              dir_.file("o")},
             {"sweep", sweep, "--quiet", "--out", dir_.file("o")}}) {
      SCOPED_TRACE(base[0] + " --t-final '" + value + "'");
      std::vector<std::string> args = base;
      args.insert(args.end(), {"--t-final", value});
      const CommandResult r = command(args);
      ASSERT_TRUE(r.exited) << r.describe();
      EXPECT_EQ(r.exit_code, 2) << r.describe();
      EXPECT_TRUE(Mentions(r.err, {"--t-final"}));
      EXPECT_EQ(r.err.find("/solver"), std::string::npos) << r.err;
      EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
      EXPECT_LT(r.err.size(), 2000u) << r.err;
      EXPECT_FALSE(fs::exists(dir_.path() / "o" / "signals.csv"));
      EXPECT_FALSE(fs::exists(dir_.path() / "o" / "cases.csv"));
    }
  }
}

TEST_F(OutputPaths, OtherBadOverridesAreBlamedOnTheirOptions) {
  for (const auto& [option, value] :
       std::vector<std::pair<std::string, std::string>>{{"--rtol", "nan"},
                                                        {"--atol", "-1"},
                                                        {"--output-interval", "inf"},
                                                        {"--max-step", "nan"},
                                                        {"--rk4-step", "0"}}) {
    SCOPED_TRACE(option + " " + value);
    EXPECT_TRUE(FlotillaError(command({"run", diagram_, "--out", dir_.file("o"), option, value}),
                              {"command line: " + option + " " + value + ": "}));
  }
}

TEST_F(OutputPaths, SweepFileSolverValueIsBlamedOnTheSweepFile) {
  write_file(dir_.file("d.json"), read_file(diagram_));
  write_file(dir_.file("s.json"), "{\"diagram\": \"d.json\", \"solver\": {\"rtol\": -1}}\n");
  EXPECT_TRUE(FlotillaError(command({"sweep", dir_.file("s.json"), "--out", dir_.file("o")}),
                            {dir_.file("s.json") + ": /solver/rtol: rtol must be a positive"}));
}

TEST_F(OutputPaths, SweepNamesItsDiagramOnce) {
  // The diagram's own t_final gives too many rows: the sweep's message names the diagram once.
  const std::string d = dir_.file("d.json");
  std::string text = read_file(diagram_);
  const auto at = text.find("\"t_final\": 0.1");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 14, "\"t_final\": 1e300");
  write_file(d, text);
  write_file(dir_.file("s.json"), "{\"diagram\": \"d.json\"}\n");
  const CommandResult r = command({"sweep", dir_.file("s.json"), "--out", dir_.file("o")});
  EXPECT_TRUE(
      FlotillaError(r, {dir_.file("s.json") + ": the diagram " + d + ": /solver/t_final: "}));
  EXPECT_EQ(count_of(r.err, d), 1u) << r.err;
}

}  // namespace
}  // namespace flotilla::error_tests::messages_test
