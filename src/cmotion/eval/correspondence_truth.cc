#include "cmotion/eval/correspondence_truth.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "cmotion/contour/contour.h"
#include "cmotion/core/check.h"

namespace cmotion {

CorrespondenceTruth TrueCorrespondence(const puppet::Pose& pose_a, const Contour& a,
                                       const puppet::Pose& pose_b, const Contour& b) {
  const int n = static_cast<int>(a.cols());
  const Eigen::VectorXd arc_b = ArcLengths(b);
  CorrespondenceTruth truth;
  truth.spacing = Perimeter(b) / static_cast<double>(b.cols());
  truth.arc = Eigen::VectorXd::Constant(n, std::numeric_limits<double>::quiet_NaN());
  truth.valid.assign(n, false);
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
    double d = std::fmod(std::abs(predicted_arc(i) - truth.arc(i)), perimeter);
    d = std::min(d, perimeter - d);
    if (d <= tolerance * truth.spacing + 1e-9) ++hits;
  }
  return valid > 0 ? static_cast<double>(hits) / valid : 1.0;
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
