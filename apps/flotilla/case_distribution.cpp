#include "apps/flotilla/case_distribution.hpp"

#include <algorithm>
#include <cstdlib>
#include <string>

#include "framework/engine/error.hpp"

#ifdef FLOTILLA_HAVE_MPI
#include <mpi.h>
#endif

namespace flotilla::cli {

namespace {

void sort_by_case(std::vector<CaseResult>& results) {
  std::sort(results.begin(), results.end(),
            [](const CaseResult& a, const CaseResult& b) { return a.index < b.index; });
}

class SingleProcess final : public CaseDistribution {
 public:
  int rank() const override { return 0; }
  int size() const override { return 1; }
  std::vector<CaseResult> gather(std::vector<CaseResult> local) override {
    sort_by_case(local);
    return local;
  }
  bool all(bool ok) override { return ok; }
};

// The number of ranks the launcher says this process has (Open MPI, MPICH/PMI), or 0.
int launcher_size() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE"})
    if (const char* v = std::getenv(name); v != nullptr) return std::atoi(v);
  return 0;
}

#ifdef FLOTILLA_HAVE_MPI
class MpiDistribution final : public CaseDistribution {
 public:
  MpiDistribution() {
    int initialized = 0;
    MPI_Initialized(&initialized);
    if (!initialized) MPI_Init(nullptr, nullptr);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
  }
  ~MpiDistribution() override {
    int finalized = 0;
    MPI_Finalized(&finalized);
    if (!finalized) MPI_Finalize();
  }
  MpiDistribution(const MpiDistribution&) = delete;
  MpiDistribution& operator=(const MpiDistribution&) = delete;

  int rank() const override { return rank_; }
  int size() const override { return size_; }

  // Each rank sends its results as JSON text (length first); rank 0 merges them.
  std::vector<CaseResult> gather(std::vector<CaseResult> local) override {
    constexpr int kLengthTag = 1, kTextTag = 2;
    if (rank_ != 0) {
      Json list = Json::array();
      for (const CaseResult& r : local) list.push_back(to_json(r));
      const std::string text = list.dump();
      long length = static_cast<long>(text.size());
      MPI_Send(&length, 1, MPI_LONG, 0, kLengthTag, MPI_COMM_WORLD);
      MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, 0, kTextTag, MPI_COMM_WORLD);
      return {};
    }
    for (int source = 1; source < size_; ++source) {
      long length = 0;
      MPI_Recv(&length, 1, MPI_LONG, source, kLengthTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      std::string text(static_cast<std::size_t>(length), '\0');
      MPI_Recv(text.data(), static_cast<int>(length), MPI_CHAR, source, kTextTag, MPI_COMM_WORLD,
               MPI_STATUS_IGNORE);
      for (const Json& r : Json::parse(text)) local.push_back(case_result_from_json(r));
    }
    sort_by_case(local);
    return local;
  }

  bool all(bool ok) override {
    int mine = ok ? 1 : 0, every = 0;
    MPI_Allreduce(&mine, &every, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
    return every == 1;
  }

 private:
  int rank_ = 0;
  int size_ = 1;
};
#endif

}  // namespace

std::unique_ptr<CaseDistribution> make_case_distribution() {
  const int ranks = launcher_size();
#ifdef FLOTILLA_HAVE_MPI
  if (ranks > 1) return std::make_unique<MpiDistribution>();
#else
  if (ranks > 1)
    throw Error("started by mpirun with " + std::to_string(ranks) +
                " ranks, but this flotilla was built without MPI (install libopenmpi-dev, "
                "scripts/setup.sh does, and rebuild)");
#endif
  return std::make_unique<SingleProcess>();
}

}  // namespace flotilla::cli
