#include "cmotion/match/assignment.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "cmotion/core/check.h"

namespace cmotion {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// LAPJV on a square row-major matrix c (dim by dim). Fills x (row -> col) and
// y (col -> row).
// Kept whole: a published algorithm (Jonker & Volgenant 1987) in its usual form.
// Its phases (column reduction, reduction transfer, augmenting row reduction,
// augmentation) stay in one body as they are printed and cited.
void Lapjv(const std::vector<double>& c, int dim, std::vector<int>& x, std::vector<int>& y) {
  auto cost = [&c, dim](int i, int j) { return c[static_cast<std::size_t>(i) * dim + j]; };
  std::vector<double> v(dim), d(dim);
  std::vector<int> free_rows(dim), collist(dim), matches(dim, 0), pred(dim);
  x.assign(dim, -1);
  y.assign(dim, -1);

  // Column reduction, last column first.
  for (int j = dim - 1; j >= 0; --j) {
    double min = cost(0, j);
    int imin = 0;
    for (int i = 1; i < dim; ++i) {
      if (cost(i, j) < min) min = cost(i, j), imin = i;
    }
    v[j] = min;
    if (++matches[imin] == 1) {
      x[imin] = j;
      y[j] = imin;
    } else if (v[j] < v[x[imin]]) {
      const int j1 = x[imin];
      x[imin] = j;
      y[j] = imin;
      y[j1] = -1;
    } else {
      y[j] = -1;
    }
  }

  // Reduction transfer from rows assigned once.
  int num_free = 0;
  for (int i = 0; i < dim; ++i) {
    if (matches[i] == 0) {
      free_rows[num_free++] = i;
    } else if (matches[i] == 1) {
      const int j1 = x[i];
      double min = kInf;
      for (int j = 0; j < dim; ++j) {
        if (j != j1) min = std::min(min, cost(i, j) - v[j]);
      }
      if (min < kInf) v[j1] -= min;
    }
  }

  // Augmenting row reduction, two passes. A row whose best and second-best
  // reduced costs differ by a rounding error would otherwise bounce between
  // columns lowering prices by that error again and again (the known
  // floating-point cycling trap): such ties count as equal, and the work of
  // each pass is capped at one row scan per row on average (structured costs, like
  // shape contexts, can otherwise bounce rows for a very long time); the
  // augmentation below handles whatever stays free.
  double scale = 0;
  for (double value : c) scale = std::max(scale, std::abs(value));
  const double tie_eps = 1e-12 * std::max(1.0, scale);
  for (int pass = 0; pass < 2 && num_free > 0; ++pass) {
    long budget = dim;
    int k = 0;
    const int prev_free = num_free;
    num_free = 0;
    while (k < prev_free) {
      const int i = free_rows[k++];
      if (--budget < 0) {  // give up reducing; keep the row free
        free_rows[num_free++] = i;
        continue;
      }
      double umin = cost(i, 0) - v[0], usubmin = kInf;
      int j1 = 0, j2 = -1;
      for (int j = 1; j < dim; ++j) {
        const double h = cost(i, j) - v[j];
        if (h < usubmin) {
          if (h >= umin) {
            usubmin = h;
            j2 = j;
          } else {
            usubmin = umin;
            umin = h;
            j2 = j1;
            j1 = j;
          }
        }
      }
      int i0 = y[j1];
      const bool strictly_better = usubmin - umin > tie_eps;
      if (strictly_better) {
        v[j1] -= usubmin - umin;
      } else if (i0 >= 0 && j2 >= 0) {
        j1 = j2;
        i0 = y[j2];
      }
      x[i] = j1;
      y[j1] = i;
      if (i0 >= 0) {
        x[i0] = -1;
        if (strictly_better) {
          free_rows[--k] = i0;  // reconsider it at once
        } else {
          free_rows[num_free++] = i0;
        }
      }
    }
  }

  // Augmentation: a shortest augmenting path (Dijkstra on reduced costs)
  // for each remaining free row.
  for (int f = 0; f < num_free; ++f) {
    const int free_row = free_rows[f];
    for (int j = 0; j < dim; ++j) {
      d[j] = cost(free_row, j) - v[j];
      pred[j] = free_row;
      collist[j] = j;
    }
    int low = 0, up = 0, last = 0, end_of_path = -1;
    double min = 0;
    bool found = false;
    while (!found) {
      if (up == low) {
        // Scan the columns not yet reached for the new minimum distance.
        last = low - 1;
        min = d[collist[up++]];
        for (int k = up; k < dim; ++k) {
          const int j = collist[k];
          const double h = d[j];
          if (h <= min) {
            if (h < min) {
              up = low;
              min = h;
            }
            collist[k] = collist[up];
            collist[up++] = j;
          }
        }
        for (int k = low; k < up; ++k) {
          if (y[collist[k]] < 0) {
            end_of_path = collist[k];
            found = true;
            break;
          }
        }
      }
      if (!found) {
        const int j1 = collist[low++];
        const int i = y[j1];
        const double h = cost(i, j1) - v[j1] - min;
        for (int k = up; k < dim; ++k) {
          const int j = collist[k];
          const double v2 = cost(i, j) - v[j] - h;
          if (v2 < d[j]) {
            pred[j] = i;
            if (v2 == min) {
              if (y[j] < 0) {
                end_of_path = j;
                found = true;
                break;
              }
              collist[k] = collist[up];
              collist[up++] = j;
            }
            d[j] = v2;
          }
        }
      }
    }
    for (int k = 0; k <= last; ++k) {
      const int j1 = collist[k];
      v[j1] += d[j1] - min;
    }
    int i;
    do {
      i = pred[end_of_path];
      y[end_of_path] = i;
      const int j1 = end_of_path;
      end_of_path = x[i];
      x[i] = j1;
    } while (i != free_row);
  }
}

}  // namespace

AssignmentResult SolveAssignment(const Eigen::MatrixXd& cost, double dummy_cost) {
  const int rows = static_cast<int>(cost.rows()), cols = static_cast<int>(cost.cols());
  CMOTION_CHECK(rows > 0 && cols > 0) << "empty cost matrix";
  CMOTION_CHECK(cost.allFinite()) << "cost matrix has a non-finite entry";
  CMOTION_CHECK(std::isfinite(dummy_cost));
  const int dim = std::max(rows, cols);
  std::vector<double> c(static_cast<std::size_t>(dim) * dim, dummy_cost);
  for (int i = 0; i < rows; ++i) {
    for (int j = 0; j < cols; ++j) c[static_cast<std::size_t>(i) * dim + j] = cost(i, j);
  }
  std::vector<int> x, y;
  if (dim == 1) {
    x = {0};
    y = {0};
  } else {
    Lapjv(c, dim, x, y);
  }
  AssignmentResult result;
  result.row_to_col.assign(rows, -1);
  result.col_to_row.assign(cols, -1);
  for (int i = 0; i < rows; ++i) {
    const int j = x[i];
    CMOTION_CHECK(j >= 0 && j < dim);
    if (j < cols) {
      result.row_to_col[i] = j;
      result.col_to_row[j] = i;
      result.cost += cost(i, j);
    }
  }
  return result;
}

}  // namespace cmotion
