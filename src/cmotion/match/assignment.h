// Linear assignment by the Jonker–Volgenant shortest augmenting path
// algorithm (LAPJV, Computing 38, 1987): the solver of the paper's eq. 1.
#pragma once

#include <vector>

#include <Eigen/Core>

namespace cmotion {

struct AssignmentResult {
  /// row_to_col[i]: the column assigned to row i, or -1 when a rectangular
  /// problem left row i on a dummy column.
  std::vector<int> row_to_col;
  /// col_to_row[j]: the row assigned to column j, or -1.
  std::vector<int> col_to_row;
  /// Sum of the real (non-dummy) costs of the assignment.
  double cost = 0;
};

/// Minimum-cost assignment for a dense `cost` matrix (rows by cols, finite
/// doubles). Square problems assign every row; rectangular ones are padded to
/// square with `dummy_cost` entries, so min(rows, cols) real pairs result.
AssignmentResult SolveAssignment(const Eigen::MatrixXd& cost, double dummy_cost = 0.0);

}  // namespace cmotion
