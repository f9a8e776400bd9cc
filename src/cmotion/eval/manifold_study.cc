#include "cmotion/eval/manifold_study.h"

#include <algorithm>
#include <cmath>
#include <random>

#include <opencv2/imgproc.hpp>

#include "cmotion/contour/contour.h"
#include "cmotion/eval/noise.h"
#include "cmotion/puppet/sequence.h"

namespace cmotion {
namespace {

double Rms(const std::vector<Points2>& a, const std::vector<Points2>& b) {
  double sum = 0;
  long count = 0;
  for (std::size_t t = 0; t < a.size(); ++t) {
    sum += (a[t] - b[t]).colwise().squaredNorm().sum();
    count += a[t].cols();
  }
  return std::sqrt(sum / static_cast<double>(count));
}

Points2 ProjectOnto(const Points2& points, const Contour& contour) {
  const Eigen::VectorXd arc = ArcLengths(contour);
  Points2 out(2, points.cols());
  for (Eigen::Index i = 0; i < points.cols(); ++i) {
    const double s =
        ProjectToPolygon(contour, arc, points.col(i), 0, static_cast<int>(contour.cols()));
    out.col(i) = PointAtArc(contour, arc, s);
  }
  return out;
}

}  // namespace

void StudyTrajectories(const std::string& motion, const ManifoldStudyOptions& o,
                       std::vector<Points2>* clean, std::vector<Points2>* damaged) {
  puppet::SequenceOptions so;
  so.motion = motion;
  so.frames = o.frames;
  so.timing.travel = 0.5;
  const puppet::Sequence seq = puppet::GenerateSequence(so);
  ContourOptions co;
  co.points = o.points;
  std::mt19937 rng(o.seed);
  std::vector<int> hurt;
  for (int k = 0; k < o.damaged_frames; ++k)
    hurt.push_back(1 + static_cast<int>(rng() % (o.frames - 1)));
  std::vector<puppet::Material> materials;
  clean->clear();
  damaged->clear();
  for (int t = 0; t < o.frames; ++t) {
    cv::Mat mask;
    puppet::RenderPose(seq.poses[t], so.render, nullptr, &mask);
    const Contour contour = ExtractContour(mask, co);
    if (t == 0) {
      for (Eigen::Index i = 0; i < contour.cols(); ++i) {
        materials.push_back(seq.poses[0].MaterialOnBoundary(contour.col(i)));
      }
    }
    Points2 truth(2, o.points);
    for (int i = 0; i < o.points; ++i) truth.col(i) = seq.poses[t].PointOf(materials[i]);
    clean->push_back(truth);
    const Points2 on_clean = ProjectOnto(truth, contour);
    cv::Mat hurt_mask =
        JitterMaskBoundary(mask, o.jitter, o.seed * 101u + static_cast<unsigned>(t));
    if (std::find(hurt.begin(), hurt.end(), t) != hurt.end()) {
      // A badly segmented arm: the near forearm thickened into a blob.
      const puppet::Capsule& arm = seq.poses[t].parts[static_cast<int>(puppet::Part::kLowerArm0)];
      const Eigen::Vector2d mid = 0.5 * (arm.a + arm.b);
      cv::circle(hurt_mask, cv::Point(static_cast<int>(mid.x()), static_cast<int>(mid.y())),
                 static_cast<int>(3 * arm.ra), cv::Scalar(255), -1);
    }
    // The segmentation's damage, as it moves each point's contour position,
    // added to the true trajectory (occlusion, which also moves the
    // projection, is not noise and is left out this way).
    damaged->push_back(truth + (ProjectOnto(truth, ExtractContour(hurt_mask, co)) - on_clean));
  }
}

std::vector<ManifoldStudyRow> RunManifoldStudy(const ManifoldStudyOptions& o) {
  std::vector<ManifoldStudyRow> rows;
  for (const std::string& motion : puppet::MotionNames()) {
    std::vector<Points2> clean, damaged;
    StudyTrajectories(motion, o, &clean, &damaged);
    const double before = Rms(damaged, clean);
    auto add = [&](const std::string& model, const ContourManifoldOptions& mo) {
      ManifoldStudyRow row;
      row.motion = motion;
      row.model = model;
      row.dims = mo.dims;
      row.clean_rms = Rms(ContourManifold(clean, mo).back_projected(), clean);
      row.noisy_rms = before;
      const ContourManifold denoised(damaged, mo);
      row.denoised_rms = Rms(denoised.back_projected(), clean);
      row.outliers = denoised.outlier_count();
      rows.push_back(row);
    };
    for (FeatureMap feature : {FeatureMap::kLiteral, FeatureMap::kWindow}) {
      for (int k : o.dims) {
        if (feature == FeatureMap::kLiteral && k > 3) continue;
        ContourManifoldOptions mo = o.manifold;
        mo.feature = feature;
        mo.back_projection = BackProjection::kTruncated;
        mo.pca_tolerance = o.truncated_pca_tolerance;
        mo.dims = k;
        add(feature == FeatureMap::kLiteral ? "literal" : "window", mo);
      }
    }
    ContourManifoldOptions mo = o.manifold;
    mo.feature = FeatureMap::kWindow;
    mo.back_projection = BackProjection::kShrunk;
    add("default", mo);
  }
  return rows;
}

}  // namespace cmotion
