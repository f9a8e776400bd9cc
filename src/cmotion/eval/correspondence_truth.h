// Ground truth for correspondence from the figure generator: where each
// contour point of one pose truly lies on another pose's contour (same body
// or another body), and the accuracy of predicted matches against it.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "cmotion/core/types.h"
#include "cmotion/puppet/puppet.h"

namespace cmotion {

struct CorrespondenceTruth {
  /// True arc length along b of each point of a (NaN where excluded).
  Eigen::VectorXd arc;
  /// False for points left out of the score.
  std::vector<bool> valid;
  /// Points whose material is ambiguous (two parts' surfaces meet there and
  /// map to places more than a sample spacing apart in b).
  int junctions = 0;
  /// Points whose material is hidden in b (not on b's outer contour).
  int hidden = 0;
  /// b's sample spacing (perimeter / number of points).
  double spacing = 0;
  /// For valid points on an arm or a leg: the arc length along b of the
  /// same material on the other side's limb (left for right), where that
  /// lies on b's contour; NaN elsewhere. A match there is a side swap, which
  /// a silhouette alone cannot tell from the truth when the two limbs look
  /// alike.
  Eigen::VectorXd mirror_arc;
};

/// For each point of contour `a` (of pose `pose_a`): its material on the
/// figure's surface, that material in `pose_b`, and its projection onto the
/// closed contour `b` (of pose_b). A point is hidden when the material lands
/// farther than max(2 px, spacing / 2) from b.
CorrespondenceTruth TrueCorrespondence(const puppet::Pose& pose_a, const Contour& a,
                                       const puppet::Pose& pose_b, const Contour& b);

/// Fraction of the valid points whose predicted arc position on b
/// (`predicted_arc`, NaN = no match) lies within `tolerance` spacings of
/// the truth, along the closed contour.
double MatchAccuracy(const Eigen::VectorXd& predicted_arc, const CorrespondenceTruth& truth,
                     const Contour& b, double tolerance = 1.0);

/// Fraction of the valid points matched within `tolerance` spacings of
/// their mirror material (truth.mirror_arc) and not of the truth.
double SwapFraction(const Eigen::VectorXd& predicted_arc, const CorrespondenceTruth& truth,
                    const Contour& b, double tolerance = 1.0);

/// Arc position on b of sample index j (for index-valued matches).
Eigen::VectorXd ArcOfIndices(const std::vector<int>& indices, const Contour& b);

}  // namespace cmotion
