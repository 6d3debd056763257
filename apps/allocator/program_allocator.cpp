#include "apps/allocator/program_allocator.hpp"

#include <cstdlib>

#ifdef FLOTILLA_WITH_MIMALLOC
#include <mimalloc.h>
#include <sys/mman.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <utility>
#endif

namespace flotilla {

#ifdef FLOTILLA_WITH_MIMALLOC
namespace {

// A block of malloc's, written (it is only looked at by address); freed by the caller.
void* malloc_probe() {
  void* probe = std::malloc(64);
  if (probe != nullptr) std::memset(probe, 0, 64);
  return probe;
}

// The mapping [begin, end) of this process that holds `address`, from /proc/self/maps;
// {0, 0} if none does (or the file cannot be read).
std::pair<std::uintptr_t, std::uintptr_t> mapping_holding(const void* address) {
  const auto a = reinterpret_cast<std::uintptr_t>(address);
  std::ifstream maps("/proc/self/maps");
  std::string line;
  while (std::getline(maps, line)) {
    std::istringstream fields(line);
    std::uintptr_t begin = 0, end = 0;
    char dash = 0;
    if (fields >> std::hex >> begin >> dash >> end && dash == '-' && begin <= a && a < end)
      return {begin, end};
  }
  return {0, 0};
}

}  // namespace
#endif

void prefer_large_pages() {
#ifdef FLOTILLA_WITH_MIMALLOC
  if (std::getenv("MIMALLOC_LARGE_OS_PAGES") != nullptr) return;  // the user's choice stands
  // The memory mimalloc maps from now on...
  mi_option_set(mi_option_large_os_pages, 1);
  // ... and the segment it has served from since the process began (32 MiB, mostly not yet
  // touched): the kernel backs its untouched 2 MiB ranges with huge pages when they are
  // first touched. Advice only: if it is refused, the pages stay 4 KiB.
  void* probe = malloc_probe();
  const auto [begin, end] = mapping_holding(probe);
  std::free(probe);
  if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#endif
}

std::string allocator_in_use() {
#ifdef FLOTILLA_WITH_MIMALLOC
  // Linked is not enough: malloc must resolve to mimalloc's (it does when libmimalloc comes
  // before the C library among the program's libraries).
  void* probe = malloc_probe();
  const bool from_mimalloc = probe != nullptr && mi_is_in_heap_region(probe);
  std::free(probe);
  if (from_mimalloc) {
    const int v = mi_version();
    return "mimalloc " + std::to_string(v / 100) + "." + std::to_string(v / 10 % 10) + "." +
           std::to_string(v % 10);
  }
#endif
  return "the C library's malloc";
}

}  // namespace flotilla
