// The right-hand-side path allocates nothing: a run ten times longer (ten times
// the steps and right-hand sides) makes exactly as many heap allocations.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "framework/json_loader.hpp"
#include "framework/simulator.hpp"
#include "tests/support/test_support.hpp"

namespace {
std::atomic<long> g_allocations{0};
}

// Counting replacements of the global allocation functions (for this test binary).
// GCC cannot see that these new/delete replacements pair malloc with free.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace flotilla {
namespace {

// Discards rows without allocating.
class NullSink final : public SignalSink {
 public:
  void begin(const std::vector<std::string>&) override {}
  void row(double, std::span<const double>) override {}
};

struct Counted {
  long allocations;
  long rhs;
};

Counted count_run(const LoadedDiagram& d, double final_time) {
  SolverSettings s = d.solver;
  s.final_time = final_time;
  const auto columns = resolve_log(d.system, d.log);
  Simulator sim(d.system, s);
  NullSink sink;
  const long before = g_allocations.load();
  const RunResult r = sim.run(columns, sink);
  const long after = g_allocations.load();
  EXPECT_EQ(r.status, RunResult::Status::kCompleted) << r.message;
  return {after - before, r.stats.rhs_evaluations};
}

class NoAllocation : public ::testing::TestWithParam<std::string> {};

TEST_P(NoAllocation, PerStepWorkAllocatesNothing) {
  const LoadedDiagram d =
      load_diagram(test::source_dir() + "/diagrams/examples/" + GetParam() + ".json");
  const Counted short_run = count_run(d, d.solver.final_time / 10.0);
  const Counted long_run = count_run(d, d.solver.final_time);
  ASSERT_GT(long_run.rhs, 5 * short_run.rhs);
  EXPECT_EQ(long_run.allocations, short_run.allocations)
      << "rhs " << short_run.rhs << " -> " << long_run.rhs;
}

INSTANTIATE_TEST_SUITE_P(Examples, NoAllocation,
                         ::testing::Values("mass_spring_damper", "sampled_data_loop",
                                           "van_der_pol_stiff"));

}  // namespace
}  // namespace flotilla
