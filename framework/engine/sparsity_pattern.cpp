#include "framework/engine/sparsity_pattern.hpp"

#include <algorithm>

namespace flotilla {

bool SparsityPattern::contains(int row, int column) const {
  const auto first = rows.begin() + column_starts[column];
  const auto last = rows.begin() + column_starts[column + 1];
  return std::binary_search(first, last, row);
}

ColumnGroups group_columns(const SparsityPattern& pattern) {
  const int n = pattern.size;
  // Row-wise copy: the columns of each row.
  std::vector<int> row_starts(n + 1, 0);
  for (int r : pattern.rows) ++row_starts[r + 1];
  for (int r = 0; r < n; ++r) row_starts[r + 1] += row_starts[r];
  std::vector<int> row_columns(pattern.rows.size());
  std::vector<int> next(row_starts.begin(), row_starts.end() - 1);
  for (int j = 0; j < n; ++j)
    for (int k = pattern.column_starts[j]; k < pattern.column_starts[j + 1]; ++k)
      row_columns[next[pattern.rows[k]]++] = j;

  // Greedy: each column takes the smallest group that no column sharing a row has taken.
  std::vector<int> group(n, -1);
  std::vector<int> taken_by;  // per group: the last column that found it taken
  int groups = 0;
  for (int j = 0; j < n; ++j) {
    for (int k = pattern.column_starts[j]; k < pattern.column_starts[j + 1]; ++k) {
      const int r = pattern.rows[k];
      for (int m = row_starts[r]; m < row_starts[r + 1]; ++m) {
        const int g = group[row_columns[m]];
        if (g >= 0) taken_by[g] = j;
      }
    }
    int g = 0;
    while (g < groups && taken_by[g] == j) ++g;
    if (g == groups) {
      ++groups;
      taken_by.push_back(-1);
    }
    group[j] = g;
  }
  ColumnGroups out;
  out.count = groups;
  out.group_starts.assign(groups + 1, 0);
  for (int g : group) ++out.group_starts[g + 1];
  for (int g = 0; g < groups; ++g) out.group_starts[g + 1] += out.group_starts[g];
  out.columns.resize(n);
  std::vector<int> fill(out.group_starts.begin(), out.group_starts.end() - 1);
  for (int j = 0; j < n; ++j) out.columns[fill[group[j]]++] = j;
  return out;
}

}  // namespace flotilla
