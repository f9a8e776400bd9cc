#include "cmotion/eval/correspondence_truth.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "cmotion/contour/contour.h"
#include "cmotion/core/check.h"

namespace cmotion {
namespace {

// The same limb part on the other side, or -1 for the trunk and head.
int MirrorPart(int part) {
  using puppet::Part;
  constexpr int kArm0 = static_cast<int>(Part::kUpperArm0),
                kArm1 = static_cast<int>(Part::kUpperArm1);
  constexpr int kLeg0 = static_cast<int>(Part::kUpperLeg0),
                kLeg1 = static_cast<int>(Part::kUpperLeg1);
  if (part >= kArm0 && part < kArm1) return part + (kArm1 - kArm0);
  if (part >= kArm1 && part < kLeg0) return part - (kArm1 - kArm0);
  if (part >= kLeg0 && part < kLeg1) return part + (kLeg1 - kLeg0);
  if (part >= kLeg1 && part < puppet::kPartCount) return part - (kLeg1 - kLeg0);
  return -1;
}

double ArcDistance(double s, double t, double perimeter) {
  const double d = std::fmod(std::abs(s - t), perimeter);
  return std::min(d, perimeter - d);
}

}  // namespace

CorrespondenceTruth TrueCorrespondence(const puppet::Pose& pose_a, const Contour& a,
                                       const puppet::Pose& pose_b, const Contour& b) {
  const int n = static_cast<int>(a.cols());
  const Eigen::VectorXd arc_b = ArcLengths(b);
  CorrespondenceTruth truth;
  truth.spacing = Perimeter(b) / static_cast<double>(b.cols());
  truth.arc = Eigen::VectorXd::Constant(n, std::numeric_limits<double>::quiet_NaN());
  truth.valid.assign(n, false);
  truth.mirror_arc = truth.arc;
  const double on_contour = std::max(2.0, 0.5 * truth.spacing);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d p = a.col(i);
    const puppet::Material m = pose_a.MaterialOnBoundary(p);
    const double d_best = std::abs(pose_a.parts[m.part].Distance(p));
    const Eigen::Vector2d q = pose_b.PointOf(m);
    // Another part whose surface passes almost as close is a junction when
    // its material lands elsewhere in b.
    bool junction = false;
    for (int part = 0; part < puppet::kPartCount && !junction; ++part) {
      if (part == m.part) continue;
      if (std::abs(pose_a.parts[part].Distance(p)) > d_best + 1.0) continue;
      const Eigen::Vector2d alt = pose_b.PointOf(pose_a.SurfaceMaterial(part, p));
      if ((alt - q).norm() > truth.spacing) junction = true;
    }
    if (junction) {
      ++truth.junctions;
      continue;
    }
    double distance = 0;
    const double s = ProjectToPolygon(b, arc_b, q, 0, static_cast<int>(b.cols()), &distance);
    if (distance > on_contour) {
      ++truth.hidden;
      continue;
    }
    truth.arc(i) = s;
    truth.valid[i] = true;
    if (const int other = MirrorPart(m.part); other >= 0) {
      puppet::Material mirror = m;
      mirror.part = other;
      double mirror_distance = 0;
      const double sm = ProjectToPolygon(b, arc_b, pose_b.PointOf(mirror), 0,
                                         static_cast<int>(b.cols()), &mirror_distance);
      if (mirror_distance <= on_contour) truth.mirror_arc(i) = sm;
    }
  }
  return truth;
}

double MatchAccuracy(const Eigen::VectorXd& predicted_arc, const CorrespondenceTruth& truth,
                     const Contour& b, double tolerance) {
  CMOTION_CHECK_EQ(predicted_arc.size(), truth.arc.size());
  const double perimeter = Perimeter(b);
  int valid = 0, hits = 0;
  for (Eigen::Index i = 0; i < predicted_arc.size(); ++i) {
    if (!truth.valid[i]) continue;
    ++valid;
    if (!std::isfinite(predicted_arc(i))) continue;
    if (ArcDistance(predicted_arc(i), truth.arc(i), perimeter) <= tolerance * truth.spacing + 1e-9)
      ++hits;
  }
  return valid > 0 ? static_cast<double>(hits) / valid : 1.0;
}

double SwapFraction(const Eigen::VectorXd& predicted_arc, const CorrespondenceTruth& truth,
                    const Contour& b, double tolerance) {
  CMOTION_CHECK_EQ(predicted_arc.size(), truth.arc.size());
  const double perimeter = Perimeter(b);
  const double within = tolerance * truth.spacing + 1e-9;
  int valid = 0, swapped = 0;
  for (Eigen::Index i = 0; i < predicted_arc.size(); ++i) {
    if (!truth.valid[i]) continue;
    ++valid;
    if (!std::isfinite(predicted_arc(i)) || !std::isfinite(truth.mirror_arc(i))) continue;
    if (ArcDistance(predicted_arc(i), truth.arc(i), perimeter) <= within) continue;
    if (ArcDistance(predicted_arc(i), truth.mirror_arc(i), perimeter) <= within) ++swapped;
  }
  return valid > 0 ? static_cast<double>(swapped) / valid : 0.0;
}

Eigen::VectorXd ArcOfIndices(const std::vector<int>& indices, const Contour& b) {
  const Eigen::VectorXd arc = ArcLengths(b);
  Eigen::VectorXd out(indices.size());
  for (std::size_t i = 0; i < indices.size(); ++i) {
    out(i) = indices[i] >= 0 ? arc(indices[i]) : std::numeric_limits<double>::quiet_NaN();
  }
  return out;
}

}  // namespace cmotion
