// No input crashes the loader: mutated versions of every example diagram (truncated,
// numbers replaced by other JSON types, keys deleted, blocks renamed to 100 kB or to
// control characters, blocks given an "atol" or "nonnegative") either load or throw a
// flotilla::Error, never another exception type, never a crash; every message is at most
// kMaxMessageBytes, valid UTF-8 and escaped.
#include <chrono>
#include <functional>
#include <map>
#include <string_view>

#include "framework/engine/message_text.hpp"
#include "tests/errors/error_test_support.hpp"

namespace flotilla::error_tests::no_crash_test {
namespace {

struct Mutant {
  std::string description;
  std::string text;
};

// Byte ranges of the numbers of a JSON text (outside strings), in order.
std::vector<std::pair<std::size_t, std::size_t>> number_spans(const std::string& text) {
  std::vector<std::pair<std::size_t, std::size_t>> spans;
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\')
        ++i;
      else if (c == '"')
        in_string = false;
      continue;
    }
    if (c == '"') {
      in_string = true;
    } else if (c == '-' || (c >= '0' && c <= '9')) {
      std::size_t j = i + 1;
      while (j < text.size() &&
             std::string_view("0123456789.eE+-").find(text[j]) != std::string_view::npos)
        ++j;
      spans.emplace_back(i, j);
      i = j - 1;
    }
  }
  return spans;
}

// JSON pointers of every block: those of the file and of every variant choice.
std::vector<Json::json_pointer> block_pointers(const Json& root) {
  std::vector<Json::json_pointer> out;
  auto add_blocks = [&](const Json& owner, const Json::json_pointer& at) {
    if (!owner.is_object() || !owner.contains("blocks") || !owner["blocks"].is_array()) return;
    for (std::size_t i = 0; i < owner["blocks"].size(); ++i) out.push_back(at / "blocks" / i);
  };
  add_blocks(root, Json::json_pointer());
  if (root.contains("variants") && root["variants"].is_object())
    for (const auto& [name, variant] : root["variants"].items())
      if (variant.contains("choices") && variant["choices"].is_object())
        for (const auto& [choice, fragment] : variant["choices"].items())
          add_blocks(fragment, Json::json_pointer() / "variants" / name / "choices" / choice);
  return out;
}

std::vector<Mutant> mutants_of(const std::string& text) {
  std::vector<Mutant> out;
  // Truncated at 20 evenly spaced byte positions (the first: an empty file).
  constexpr int kCuts = 20;
  for (int k = 0; k < kCuts; ++k) {
    const std::size_t at = text.size() * static_cast<std::size_t>(k) / kCuts;
    out.push_back({"truncated at byte " + std::to_string(at), text.substr(0, at)});
  }
  // Each of the first numbers replaced by a value of each other JSON type.
  constexpr std::size_t kNumbers = 30;
  const auto spans = number_spans(text);
  for (std::size_t n = 0; n < std::min(kNumbers, spans.size()); ++n) {
    const auto [begin, end] = spans[n];
    for (const char* replacement : {"null", "\"x\"", "[]", "{}"})
      out.push_back({"number " + std::to_string(n) + " (" + text.substr(begin, end - begin) +
                         ", byte " + std::to_string(begin) + ") replaced by " + replacement,
                     text.substr(0, begin) + replacement + text.substr(end)});
  }
  // Each key deleted in turn: of each block, of each block's params, of the file,
  // of each connection and of the solver.
  const Json root = Json::parse(text);
  std::vector<Json::json_pointer> owners = block_pointers(root);
  for (const auto& block : block_pointers(root))
    if (root[block].contains("params")) owners.push_back(block / "params");
  owners.push_back(Json::json_pointer());
  if (root.contains("connections"))
    for (std::size_t i = 0; i < root["connections"].size(); ++i)
      owners.push_back(Json::json_pointer() / "connections" / i);
  if (root.contains("solver")) owners.push_back(Json::json_pointer() / "solver");
  for (const auto& owner : owners)
    for (const auto& [key, value] : root[owner].items()) {
      Json copy = root;
      copy[owner].erase(key);
      out.push_back({"key " + owner.to_string() + "/" + key + " deleted", copy.dump(2)});
    }
  // The first blocks renamed: 100 kB long, or with control characters and a right-to-left
  // override (the connections to the old name break too). Messages stay short and escaped.
  const std::vector<std::string> names = {std::string(100000, 'q'), "a\x1b[31m\nb\xe2\x80\xae\x07"};
  const auto blocks = block_pointers(root);
  for (std::size_t b = 0; b < std::min<std::size_t>(3, blocks.size()); ++b)
    for (std::size_t n = 0; n < names.size(); ++n) {
      Json copy = root;
      copy[blocks[b] / "name"] = names[n];
      out.push_back({"block " + blocks[b].to_string() + " renamed (" + std::to_string(n) + ")",
                     copy.dump(2)});
    }
  // The first blocks given state options, right or wrong for their state count.
  const std::vector<std::pair<const char*, Json>> options = {{"atol", -1.0},
                                                             {"atol", Json::array({1e-9, 1e-9})},
                                                             {"atol", "=1e-300 * 1e-300"},
                                                             {"nonnegative", "yes"},
                                                             {"nonnegative", true}};
  for (std::size_t b = 0; b < std::min<std::size_t>(3, blocks.size()); ++b)
    for (const auto& [key, value] : options) {
      Json copy = root;
      copy[blocks[b] / key] = value;
      out.push_back(
          {"block " + blocks[b].to_string() + " given " + key + " " + value.dump(), copy.dump(2)});
    }
  return out;
}

TEST(ErrorsNoCrash, MutatedExamplesLoadOrThrowAFlotillaError) {
  const auto start = std::chrono::steady_clock::now();
  const fs::path examples = source_path("diagrams/examples");
  TempDir dir("mutants");
  fs::copy(examples, dir.path(), fs::copy_options::recursive);

  std::vector<fs::path> files, top_level;
  for (const auto& entry : fs::recursive_directory_iterator(dir.path()))
    if (entry.is_regular_file() && entry.path().extension() == ".json") {
      files.push_back(entry.path());
      if (entry.path().parent_path() == dir.path()) top_level.push_back(entry.path());
    }
  std::sort(files.begin(), files.end());
  ASSERT_GE(top_level.size(), 3u);

  int loads = 0, loaded = 0, rejected = 0, failures = 0, unclean = 0;
  auto try_load = [&](const fs::path& path, const std::string& what) {
    ++loads;
    try {
      load_diagram(path.string());
      ++loaded;
    } catch (const Error& e) {
      ++rejected;
      if (auto clean = CleanMessage(e.what(), kMaxMessageBytes); !clean && ++unclean <= 20)
        ADD_FAILURE() << what << ": loading " << path.filename() << ": " << clean.message();
    } catch (const std::exception& e) {
      if (++failures <= 20)
        ADD_FAILURE() << what << ": loading " << path.filename() << " threw " << typeid(e).name()
                      << ", not a flotilla::Error: " << e.what();
    }
  };

  // The top-level diagrams that name `name` (a subsystem file, by its path from them).
  std::map<fs::path, std::string> top_texts;
  for (const auto& top : top_level) top_texts[top] = read_file(top);
  auto including = [&](const std::string& name) {
    std::vector<fs::path> out;
    for (const auto& [top, text] : top_texts)
      if (text.find("\"" + name + "\"") != std::string::npos) out.push_back(top);
    return out;
  };

  for (const auto& file : files) {
    const std::string original = read_file(file);
    const bool is_top_level = file.parent_path() == dir.path();
    const std::string name = fs::relative(file, dir.path()).string();
    const std::vector<fs::path> includers =
        is_top_level ? std::vector<fs::path>{} : including(name);
    if (!is_top_level) {
      EXPECT_FALSE(includers.empty()) << name << " is included by no example";
    }
    for (const Mutant& m : mutants_of(original)) {
      write_file(file, m.text);
      const std::string what = name + ": " + m.description;
      try_load(file, what);
      // A subsystem file is loaded on its own and through the diagrams that include it.
      for (const auto& top : includers) try_load(top, what);
    }
    write_file(file, original);
  }
  EXPECT_EQ(failures, 0) << failures << " of " << loads << " loads threw a non-flotilla exception";
  EXPECT_EQ(unclean, 0) << unclean << " of " << rejected << " messages were long or unescaped";
  // The mutations must exercise both outcomes.
  EXPECT_GT(loaded, 0);
  EXPECT_GT(rejected, loads / 2);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  RecordProperty("loads", loads);
  RecordProperty("seconds", std::to_string(seconds));
  EXPECT_LT(seconds, 20.0) << loads << " loads";
}

}  // namespace
}  // namespace flotilla::error_tests::no_crash_test
