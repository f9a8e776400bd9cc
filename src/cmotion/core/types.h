// Shared geometric types.
#pragma once

#include <Eigen/Core>

namespace cmotion {

/// A closed contour: 2 by n points, pixels, image frame (x right, y down),
/// in traversal order; the last point connects back to the first.
using Contour = Eigen::Matrix<double, 2, Eigen::Dynamic>;

/// A set of 2D points (2 by n, pixels, image frame), not necessarily closed.
using Points2 = Eigen::Matrix<double, 2, Eigen::Dynamic>;

/// Index i taken around a cycle of n (n > 0): in [0, n) for any i.
inline int CyclicIndex(int i, int n) { return ((i % n) + n) % n; }

}  // namespace cmotion
