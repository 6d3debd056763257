#pragma once
// How the cases of a sweep are shared among processes: one process (a plain run), or the
// ranks of an MPI job (`mpirun -n K flotilla sweep ...`, Open MPI), case i going to rank
// i mod K, rank 0 gathering every result and writing the files.
#include <memory>
#include <vector>

#include "framework/studies/sweep_runner.hpp"

namespace flotilla::cli {

class CaseDistribution {
 public:
  virtual ~CaseDistribution() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  // On rank 0: every rank's results, in case order; on the others: empty.
  virtual std::vector<CaseResult> gather(std::vector<CaseResult> local) = 0;
  // Whether `ok` holds on every rank (a collective call: every rank must make it).
  virtual bool all(bool ok) = 0;
  bool owns(int case_index) const { return case_index % size() == rank(); }
};

// MPI when the process was started by mpirun (with more than one rank) and this build has
// MPI; else the single process. Throws Error when started by mpirun in a build without MPI.
std::unique_ptr<CaseDistribution> make_case_distribution();

}  // namespace flotilla::cli
