// The symmetric shape distance of the paper's eq. 16, used by repair to find
// the reference postures most like the frames beside a gap.
#pragma once

#include "cmotion/core/types.h"
#include "cmotion/match/shape_context.h"

namespace cmotion {

/// D(A, B) = (1/|A|) Σ_{a ∈ A} Cost(a, π_AB(a)) + (1/|B|) Σ_{b ∈ B} Cost(b, π_BA(b)):
/// the mean χ² shape-context cost (eq. 2) of the optimal assignment from A
/// to B plus that from B to A. Points left on a dummy when the counts differ
/// cost 1, the χ² maximum. 0 for identical shapes; invariant to translation
/// and scale.
double ShapeDistance(const Contour& a, const Contour& b, const ShapeContextOptions& options = {});

/// The same from precomputed histograms (rows of ShapeContexts).
double ShapeDistanceFromHistograms(const Eigen::MatrixXd& ha, const Eigen::MatrixXd& hb);

}  // namespace cmotion
