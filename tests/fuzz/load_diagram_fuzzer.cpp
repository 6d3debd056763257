// libFuzzer target: feeds arbitrary bytes to flotilla::load_diagram as a diagram file, and
// describes / renders the diagram when it loads. A flotilla::Error is an expected outcome
// (a bad file); anything else (another exception, a crash, a sanitizer report) is a bug.
//
// At start-up a per-process temporary directory is made with copies of the repository's
// diagrams/, models/*.json, schema/ and the subsystem parts of tests/data, laid out so that
// the relative references that the repository's diagrams and tests make resolve from the
// input file <tmp>/diagrams/fuzz/fuzz_input.json:
//   subsystems/vessel.json, subsystems/mass_spring_damper_plant.json   -> diagrams/fuzz/subsystems/
//   ../../models/cybership2.json (and, from subsystems/, ../../../models/) -> <tmp>/models/
//   ../parts/*.json, ../subsystems/*.json (tests/data/bad)            -> diagrams/parts,
//   diagrams/subsystems parts/integrating_lag.json (tests/data/good)                      ->
//   diagrams/fuzz/parts/
//
// FLOTILLA_SOURCE_DIR is the repository root (set by tests/fuzz/CMakeLists.txt; the
// environment variable FLOTILLA_SOURCE_DIR overrides it).
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

#include "framework/engine/error.hpp"
#include "framework/io/describe.hpp"
#include "framework/io/json_loader.hpp"

#ifndef FLOTILLA_SOURCE_DIR
#define FLOTILLA_SOURCE_DIR "."
#endif

namespace fs = std::filesystem;

namespace {

fs::path g_root;   // the per-process temporary directory
fs::path g_input;  // <root>/diagrams/fuzz/fuzz_input.json

// Copies every regular file under from into to (recursively), merging with what is there.
void copy_tree(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  if (!fs::is_directory(from, ec)) return;
  fs::create_directories(to);
  fs::copy(from, to, fs::copy_options::recursive | fs::copy_options::overwrite_existing, ec);
  if (ec) {
    std::fprintf(stderr, "fuzz: cannot copy %s to %s: %s\n", from.c_str(), to.c_str(),
                 ec.message().c_str());
    std::abort();
  }
}

void remove_root() {
  std::error_code ec;
  if (!g_root.empty()) fs::remove_all(g_root, ec);
}

void set_up() {
  const char* env = std::getenv("FLOTILLA_SOURCE_DIR");
  const fs::path source = env != nullptr ? fs::path(env) : fs::path(FLOTILLA_SOURCE_DIR);
  if (!fs::is_directory(source / "diagrams")) {
    std::fprintf(stderr, "fuzz: %s has no diagrams/ (set FLOTILLA_SOURCE_DIR)\n", source.c_str());
    std::abort();
  }

  std::string pattern = (fs::temp_directory_path() / "flotilla-fuzz-XXXXXX").string();
  if (mkdtemp(pattern.data()) == nullptr) {
    std::perror("fuzz: mkdtemp");
    std::abort();
  }
  g_root = pattern;
  std::atexit(remove_root);

  copy_tree(source / "diagrams", g_root / "diagrams");
  copy_tree(source / "schema", g_root / "schema");
  fs::create_directories(g_root / "models");
  for (const auto& entry : fs::directory_iterator(source / "models")) {
    if (entry.path().extension() == ".json")
      fs::copy_file(entry.path(), g_root / "models" / entry.path().filename(),
                    fs::copy_options::overwrite_existing);
  }

  const fs::path fuzz = g_root / "diagrams" / "fuzz";
  fs::create_directories(fuzz / "subsystems");
  for (const auto& entry : fs::directory_iterator(source / "diagrams")) {
    if (entry.is_directory()) copy_tree(entry.path() / "subsystems", fuzz / "subsystems");
  }
  const fs::path data = source / "tests" / "data";
  copy_tree(data / "bad" / "parts", g_root / "diagrams" / "parts");
  copy_tree(data / "good" / "parts", g_root / "diagrams" / "parts");
  copy_tree(data / "bad" / "subsystems", g_root / "diagrams" / "subsystems");
  copy_tree(data / "good" / "parts", fuzz / "parts");

  g_input = fuzz / "fuzz_input.json";
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) {
  set_up();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  {
    std::ofstream out(g_input, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    if (!out) {
      std::fprintf(stderr, "fuzz: cannot write %s\n", g_input.c_str());
      std::abort();
    }
  }
  try {
    const flotilla::LoadedDiagram diagram = flotilla::load_diagram(g_input.string());
    const std::string text = flotilla::describe(diagram);
    const std::string dot = flotilla::to_dot(diagram);
    if (text.empty() && dot.empty()) std::abort();  // keeps the results alive
  } catch (const flotilla::Error&) {
    // A bad diagram, reported as it should be. Any other exception escapes to libFuzzer.
  }
  return 0;
}
