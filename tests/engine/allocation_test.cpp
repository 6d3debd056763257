// The right-hand-side path allocates nothing, counted at malloc (so Eigen
// temporaries are seen too), for every diagram of the repository.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <new>
#include <string>
#include <vector>

#include "framework/engine/simulator.hpp"
#include "framework/io/json_loader.hpp"
#include "tests/support/test_support.hpp"

namespace {
std::atomic<long> g_allocations{0};
}

// Counting interposition of glibc's allocator for this test binary: operator new and
// Eigen's aligned allocation both end in malloc (or calloc, realloc, posix_memalign).
// Sanitizer builds bring their own allocator; there the count stays 0 and the test skips.
#if !defined(__SANITIZE_ADDRESS__) && defined(__GLIBC__)
#define FLOTILLA_COUNT_ALLOCATIONS 1
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void* malloc(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_realloc(p, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  *out = __libc_memalign(alignment, size);
  return *out == nullptr ? 12 /* ENOMEM */ : 0;
}
}
#endif

namespace flotilla::allocation_test {
namespace {

// Discards rows without allocating.
class NullSink final : public SignalSink {
 public:
  void begin(const std::vector<std::string>&) override {}
  void row(double, std::span<const double>) override {}
};

class NoAllocation : public ::testing::TestWithParam<std::string> {};

// A short run sets every state and held output; then 1000 right-hand sides at the
// state it ended in (or where a Stop block ended it), and at perturbed states, allocate
// nothing. (CVODE itself allocates
// a vector header per difference-quotient Jacobian, outside the right-hand side.)
TEST_P(NoAllocation, RightHandSideAllocatesNothing) {
#ifndef FLOTILLA_COUNT_ALLOCATIONS
  GTEST_SKIP() << "allocations are not counted in this build (sanitizer or non-glibc)";
#endif
  const LoadedDiagram d = load_diagram(test::source_dir() + "/diagrams/" + GetParam() + ".json");
  SolverSettings s = d.solver;
  s.final_time = s.start_time + std::min(1.0, s.final_time - s.start_time);
  const auto columns = resolve_log(d.system, d.log);
  Simulator sim(d.system, s);
  NullSink sink;
  const long before_run = g_allocations.load();
  const RunResult::Status status = sim.run(columns, sink).status;
  ASSERT_TRUE(status == RunResult::Status::kCompleted || status == RunResult::Status::kStopped);
  ASSERT_GT(g_allocations.load(), before_run);  // the counter sees the run's own set-up

  std::vector<double> x = sim.state();
  std::vector<double> xdot(x.size());
  const long before = g_allocations.load();
  for (int k = 0; k < 1000; ++k) {
    for (std::size_t i = 0; i < x.size(); ++i) x[i] = sim.state()[i] * (1.0 + 1e-6 * (k % 7));
    ASSERT_EQ(sim.evaluate_rhs(s.final_time + 1e-3 * k, x.data(), xdot.data()), 0);
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
}

// Every diagram of diagrams/examples, and the paper's formation.
std::vector<std::string> diagrams_to_check() {
  std::vector<std::string> out;
  for (const auto& entry :
       std::filesystem::directory_iterator(test::source_dir() + "/diagrams/examples"))
    if (entry.path().extension() == ".json")
      out.push_back("examples/" + entry.path().stem().string());
  std::sort(out.begin(), out.end());
  out.push_back("paper/formation");
  return out;
}

INSTANTIATE_TEST_SUITE_P(Examples, NoAllocation, ::testing::ValuesIn(diagrams_to_check()),
                         [](const auto& info) {
                           std::string n = info.param;
                           for (char& c : n)
                             if (c == '/') c = '_';
                           return n;
                         });

}  // namespace
}  // namespace flotilla::allocation_test

// This file's alone: a unity build compiles the next test file in the same unit.
#undef FLOTILLA_COUNT_ALLOCATIONS
