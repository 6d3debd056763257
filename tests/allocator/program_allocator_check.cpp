// The programs' allocator (apps/allocator/program_allocator.hpp), in a test program linked as
// the command line is: malloc is mimalloc's (where the build has it), the command line says
// so, and prefer_large_pages() advises huge pages for the memory malloc serves from.
// (Its own executable: flotilla_tests is not linked with mimalloc.)
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "apps/allocator/program_allocator.hpp"

namespace flotilla::program_allocator_check {
namespace {

std::string output_of(const std::string& command) {
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  std::string out;
  std::array<char, 256> buffer{};
  while (pipe && std::fgets(buffer.data(), buffer.size(), pipe.get())) out += buffer.data();
  return out;
}

#ifdef FLOTILLA_WITH_MIMALLOC
constexpr bool kWithMimalloc = true;
#else
constexpr bool kWithMimalloc = false;
#endif

TEST(ProgramAllocator, IsMimallocWhereTheBuildHasIt) {
  const std::string in_use = allocator_in_use();
  if (kWithMimalloc)
    EXPECT_EQ(in_use.rfind("mimalloc 2.", 0), 0u) << in_use;
  else
    EXPECT_EQ(in_use, "the C library's malloc");
}

TEST(ProgramAllocator, TheCommandLineRunsOnIt) {
  const std::string version = output_of(std::string(FLOTILLA_BINARY) + " --version");
  EXPECT_NE(version.find("allocator: " + allocator_in_use() + ")"), std::string::npos) << version;
}

// The VmFlags of the mapping of /proc/self/smaps that holds `address` ("" if none does).
std::string vm_flags_of(const void* address) {
  const auto a = reinterpret_cast<std::uintptr_t>(address);
  std::ifstream smaps("/proc/self/smaps");
  std::string line;
  bool inside = false;
  while (std::getline(smaps, line)) {
    std::uintptr_t begin = 0, end = 0;
    char dash = 0;
    std::istringstream fields(line);
    if (fields >> std::hex >> begin >> dash >> end && dash == '-') {
      inside = begin <= a && a < end;
    } else if (inside && line.rfind("VmFlags:", 0) == 0) {
      return line.substr(8);
    }
  }
  return "";
}

bool transparent_huge_pages_never() {
  std::ifstream mode("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string text;
  std::getline(mode, text);
  return text.empty() || text.find("[never]") != std::string::npos;
}

TEST(ProgramAllocator, PrefersLargePagesForWhatMallocServesFrom) {
  if (!kWithMimalloc) GTEST_SKIP() << "built without mimalloc: prefer_large_pages does nothing";
  unsetenv("MIMALLOC_LARGE_OS_PAGES");
  std::vector<char> before(64);  // malloc'd before the advice, as main's first blocks are
  prefer_large_pages();
  // " hg": madvise(MADV_HUGEPAGE) was given for the mapping (proc(5)).
  EXPECT_NE((" " + vm_flags_of(before.data()) + " ").find(" hg "), std::string::npos)
      << vm_flags_of(before.data());
  // Memory mapped after the advice: 256 MiB touched, then its mapping's flags.
  std::vector<char> large(std::size_t{256} << 20, 1);
  EXPECT_NE((" " + vm_flags_of(large.data()) + " ").find(" hg "), std::string::npos)
      << vm_flags_of(large.data());
  // Whether the kernel then grants huge pages depends on its free memory at the time: the
  // figure is printed, not asserted (docs/performance.md has the page faults it saves).
  if (transparent_huge_pages_never()) return;
  std::ifstream rollup("/proc/self/smaps_rollup");
  std::string line;
  while (std::getline(rollup, line))
    if (line.rfind("AnonHugePages:", 0) == 0) std::cout << "huge pages in use: " << line << "\n";
}

}  // namespace
}  // namespace flotilla::program_allocator_check
