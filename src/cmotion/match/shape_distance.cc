#include "cmotion/match/shape_distance.h"

#include <algorithm>

#include "cmotion/match/assignment.h"

namespace cmotion {

double ShapeDistanceFromHistograms(const Eigen::MatrixXd& ha, const Eigen::MatrixXd& hb) {
  const Eigen::MatrixXd cost = ChiSquaredCosts(ha, hb);
  constexpr double kDummy = 1.0;  // the largest value eq. 2 takes
  const AssignmentResult ab = SolveAssignment(cost, kDummy);
  const AssignmentResult ba = SolveAssignment(cost.transpose(), kDummy);
  const double unmatched_a =
      static_cast<double>(std::count(ab.row_to_col.begin(), ab.row_to_col.end(), -1));
  const double unmatched_b =
      static_cast<double>(std::count(ba.row_to_col.begin(), ba.row_to_col.end(), -1));
  return (ab.cost + kDummy * unmatched_a) / static_cast<double>(ha.rows()) +
         (ba.cost + kDummy * unmatched_b) / static_cast<double>(hb.rows());
}

double ShapeDistance(const Contour& a, const Contour& b, const ShapeContextOptions& options) {
  return ShapeDistanceFromHistograms(ShapeContexts(a, options), ShapeContexts(b, options));
}

}  // namespace cmotion
