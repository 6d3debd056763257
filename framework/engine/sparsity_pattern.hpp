#pragma once
// A sparsity pattern of a square matrix (the right-hand side's Jacobian d(x_dot)/dx for
// the sparse direct solver), and the column grouping that lets a few right-hand-side
// calls fill it by differences. The integrators see this, not the diagram it came from.
#include <vector>

namespace flotilla {

// Compressed sparse columns: the rows of column j are rows[column_starts[j] ..
// column_starts[j + 1]), sorted.
struct SparsityPattern {
  int size = 0;
  std::vector<int> column_starts;
  std::vector<int> rows;
  long nonzeros() const { return static_cast<long>(rows.size()); }
  bool contains(int row, int column) const;
};

// A partition of the columns into groups (colours) of which no two columns share a row
// (Curtis, Powell and Reid 1974): perturbing every column of a group at once, one
// right-hand side gives all of their Jacobian columns by differences. Greedy, in column
// order; the number of colours is at least the densest row's count.
struct ColumnGroups {
  int count = 0;
  std::vector<int>
      group_starts;  // columns of group g: columns[group_starts[g] .. group_starts[g + 1])
  std::vector<int> columns;
};

ColumnGroups group_columns(const SparsityPattern& pattern);

}  // namespace flotilla
