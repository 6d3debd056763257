#pragma once
// The sparsity pattern of the right-hand side's Jacobian d(x_dot)/dx, derived from the
// diagram's structure, and the column grouping that lets a few right-hand-side calls
// fill it by differences.
//
// Which state derivatives can depend on which states follows from the wiring: an output
// port reads its block's states and the inputs it feeds through; an input reads what its
// driver's port reads; a block's derivatives read its inputs and, as the block declares
// (StateCoupling), its own states. Discrete outputs are held between sample hits and
// read no continuous state. The pattern is a superset of the true nonzeros (a port is
// one unit: an output reads every state its inputs can carry) and holds every diagonal
// entry, which CVODE's I - gamma J needs.
#include <vector>

#include "framework/system.hpp"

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

SparsityPattern jacobian_pattern(const System& system);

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
