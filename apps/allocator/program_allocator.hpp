#pragma once
// The allocator of Flotilla's programs (the command line and the benchmark): mimalloc
// (Debian's libmimalloc), linked into the program so that it replaces the C library's
// malloc for the whole process, the libraries, SUNDIALS and any plugin included.
//
// Loading a diagram makes many small allocations (names, source locations, parameters,
// blocks); on this project's machines the C library's malloc and the page faults of the
// memory it touches for the first time were half of the time of loading 12,000 blocks, and
// its scattering of the blocks among the loader's strings made a right-hand side of 10^5
// blocks miss the cache on most of them (docs/performance.md, "Allocator").
//
// Only programs choose it: the Python module runs inside an interpreter that has allocated
// with the C library's malloc before the module is loaded.
#include <string>

namespace flotilla {

// Asks the allocator for 2 MiB pages (transparent huge pages, where the kernel grants them
// on request) unless the environment sets MIMALLOC_LARGE_OS_PAGES: one page fault per 2 MiB
// instead of per 4 KiB. Call first thing in main; without mimalloc it does nothing.
void prefer_large_pages();

// "mimalloc 2.0.9" when malloc's memory comes from mimalloc, else "the C library's malloc"
// (for --version, and the test that the program really runs on the allocator it links).
std::string allocator_in_use();

}  // namespace flotilla
