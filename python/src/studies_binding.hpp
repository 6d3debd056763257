#pragma once
// Comparisons and sweeps from Python: the same runs and files as `flotilla compare` and
// `flotilla sweep`, with every choice's log also in memory (NumPy arrays) and the cases'
// results returned.
#include <pybind11/pybind11.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "framework/engine/solver_overrides.hpp"
#include "framework/io/loaded_diagram.hpp"

namespace flotilla::python {

// `flotilla compare` into `out`: returns {choice: run dict (run_binding.hpp, without
// "report": it is in out/<choice>/run.json)}, plus "table" (comparison.md's path) and
// "figures" (the figures' paths) and "raised".
pybind11::dict compare_into(const std::string& diagram, const std::string& variant,
                            const std::vector<std::string>& choices, const LoadOptions& fixed,
                            const SolverOverrides& overrides, const std::string& out, bool figures);

// Runs a sweep (a file, or its JSON `text` as if it were the file `path`): returns the
// cases with their results, cases.csv's text, the summary (JSON text and markdown), whether
// it completed, and "raised". With `out`, writes the files `flotilla sweep --out` writes.
pybind11::dict run_sweep(const std::string& path, const std::optional<std::string>& text,
                         std::optional<double> t_final, std::optional<int> seeds,
                         const std::optional<std::string>& out, std::int64_t max_blocks);

}  // namespace flotilla::python
