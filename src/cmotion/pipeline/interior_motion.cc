#include "cmotion/pipeline/interior_motion.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

#include "cmotion/core/check.h"
#include "cmotion/core/parallel.h"
#include "cmotion/match/tps.h"

namespace cmotion {
namespace {

// Most contour points a TPS is fitted to (as the carving's): evenly spaced.
constexpr int kTpsPoints = 100;
// The flow's box grown by this many pixels beyond the two silhouettes.
constexpr int kBoxPad = 16;

cv::Mat Gray(const cv::Mat& image) {
  cv::Mat gray;
  cv::cvtColor(image, gray, image.channels() == 4 ? cv::COLOR_BGRA2GRAY : cv::COLOR_BGR2GRAY);
  return gray;
}

// Bilinear sample of a CV_32FC2 field (at least 2 by 2) at array
// coordinates (x, y), clamped to its edges.
cv::Vec2f Sample(const cv::Mat& field, double x, double y) {
  x = std::clamp(x, 0.0, field.cols - 1.0);
  y = std::clamp(y, 0.0, field.rows - 1.0);
  const int x0 = std::min(static_cast<int>(x), field.cols - 2);
  const int y0 = std::min(static_cast<int>(y), field.rows - 2);
  const float wx = static_cast<float>(x - x0), wy = static_cast<float>(y - y0);
  const cv::Vec2f a = field.at<cv::Vec2f>(y0, x0), b = field.at<cv::Vec2f>(y0, x0 + 1);
  const cv::Vec2f c = field.at<cv::Vec2f>(y0 + 1, x0), d = field.at<cv::Vec2f>(y0 + 1, x0 + 1);
  return (1 - wy) * ((1 - wx) * a + wx * b) + wy * ((1 - wx) * c + wx * d);
}

bool InsideMask(const cv::Mat& mask, const Eigen::Vector2d& p) {
  const int x = static_cast<int>(std::floor(p.x())), y = static_cast<int>(std::floor(p.y()));
  return x >= 0 && y >= 0 && x < mask.cols && y < mask.rows && mask.at<uchar>(y, x) > 127;
}

// Mean over B, G, R of the absolute difference between the pixels of `a`
// at p and of `b` at q (nearest pixel, clamped).
double ColourDifference(const cv::Mat& a, const Eigen::Vector2d& p, const cv::Mat& b,
                        const Eigen::Vector2d& q) {
  const auto at = [](const cv::Mat& m, const Eigen::Vector2d& r) {
    const int x = std::clamp(static_cast<int>(std::floor(r.x())), 0, m.cols - 1);
    const int y = std::clamp(static_cast<int>(std::floor(r.y())), 0, m.rows - 1);
    const uchar* px = m.ptr<uchar>(y) + static_cast<std::size_t>(x) * m.channels();
    return cv::Vec3d(px[0], px[1], px[2]);
  };
  const cv::Vec3d d = at(a, p) - at(b, q);
  return (std::abs(d[0]) + std::abs(d[1]) + std::abs(d[2])) / 3;
}

// Evenly spaced columns of a and b (at most kTpsPoints), as a TPS from a to b.
ThinPlateSpline FitSubsampled(const Points2& a, const Points2& b) {
  CMOTION_CHECK_EQ(a.cols(), b.cols());
  const int count = std::min<int>(kTpsPoints, static_cast<int>(a.cols()));
  Points2 src(2, count), dst(2, count);
  for (int k = 0; k < count; ++k) {
    const int i = static_cast<int>(static_cast<long>(k) * a.cols() / count);
    src.col(k) = a.col(i);
    dst.col(k) = b.col(i);
  }
  return ThinPlateSpline(src, dst, 0.1);
}

// Distance from p to the closed polygon's nearest edge.
double DistanceToPolygon(const Points2& polygon, const Eigen::Vector2d& p) {
  double best = std::numeric_limits<double>::infinity();
  const Eigen::Index n = polygon.cols();
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Vector2d a = polygon.col(i), b = polygon.col((i + 1) % n);
    const Eigen::Vector2d ab = b - a;
    const double len2 = ab.squaredNorm();
    const double s = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, (a + s * ab - p).norm());
  }
  return best;
}

// A dense flow field on a box of the frames, at a reduced size.
struct Flow {
  cv::Mat field;          // CV_32FC2, the small image's pixels
  cv::Rect box;           // of the frames
  double sx = 1, sy = 1;  // small size over box size

  // The displacement (pixels of the frames) at each of `points`.
  Points2 At(const Points2& points) const {
    Points2 shift = Points2::Zero(2, points.cols());
    if (field.empty()) return shift;
    for (Eigen::Index i = 0; i < points.cols(); ++i) {
      // Pixel j of the small image has its centre at box + (j + 0.5) / s.
      const cv::Vec2f f =
          Sample(field, (points(0, i) - box.x) * sx - 0.5, (points(1, i) - box.y) * sy - 0.5);
      shift(0, i) = static_cast<double>(f[0]) / sx;
      shift(1, i) = static_cast<double>(f[1]) / sy;
    }
    return shift;
  }
};

// DIS flow from frame a to frame b on the box of both masks.
Flow ComputeFlow(const cv::Mat& image_a, const cv::Mat& mask_a, const cv::Mat& image_b,
                 const cv::Mat& mask_b, const InteriorMotionOptions& options) {
  options.Check();
  CMOTION_CHECK(image_a.size() == image_b.size() && image_a.type() == image_b.type())
      << "the two frames' size and type";
  CMOTION_CHECK(mask_a.size() == image_a.size() && mask_b.size() == image_a.size())
      << "masks of the frames' size";
  Flow flow;
  cv::Rect box = cv::boundingRect(mask_a) | cv::boundingRect(mask_b);
  if (box.area() == 0) return flow;
  box = cv::Rect(box.x - kBoxPad, box.y - kBoxPad, box.width + 2 * kBoxPad,
                 box.height + 2 * kBoxPad) &
        cv::Rect(0, 0, image_a.cols, image_a.rows);
  cv::Mat a = Gray(image_a(box)), b = Gray(image_b(box));
  if (options.scale < 1) {
    const cv::Size small(std::max(8, static_cast<int>(std::lround(box.width * options.scale))),
                         std::max(8, static_cast<int>(std::lround(box.height * options.scale))));
    cv::resize(a, a, small, 0, 0, cv::INTER_AREA);
    cv::resize(b, b, small, 0, 0, cv::INTER_AREA);
  }
  flow.box = box;
  flow.sx = static_cast<double>(a.cols) / box.width;
  flow.sy = static_cast<double>(a.rows) / box.height;
  cv::Ptr<cv::DISOpticalFlow> dis = cv::DISOpticalFlow::create(cv::DISOpticalFlow::PRESET_MEDIUM);
  dis->calc(a, b, flow.field);
  return flow;
}

// Points moved from frame a to frame b by `flow`; a point stays trusted
// while it lands inside b's silhouette with its colour kept.
void Step(const Flow& flow, const cv::Mat& image_a, const cv::Mat& image_b, const cv::Mat& mask_b,
          const Points2& from, const std::vector<char>& trusted_from,
          const InteriorMotionOptions& options, Points2* to, std::vector<char>* trusted_to) {
  *to = from + flow.At(from);
  trusted_to->assign(from.cols(), 0);
  for (Eigen::Index i = 0; i < from.cols(); ++i) {
    (*trusted_to)[i] =
        trusted_from[i] && InsideMask(mask_b, to->col(i)) &&
        ColourDifference(image_a, from.col(i), image_b, to->col(i)) <= options.colour_tolerance;
  }
}

}  // namespace

void InteriorMotionOptions::Check() const {
  CMOTION_CHECK(scale > 0 && scale <= 1) << "InteriorMotionOptions.scale " << scale;
  CMOTION_CHECK(weight > 0) << "InteriorMotionOptions.weight " << weight;
  CMOTION_CHECK_GE(contour_margin, 0) << "InteriorMotionOptions.contour_margin";
  CMOTION_CHECK_GE(colour_tolerance, 0) << "InteriorMotionOptions.colour_tolerance";
}

Points2 FlowAt(const cv::Mat& image_a, const cv::Mat& mask_a, const cv::Mat& image_b,
               const cv::Mat& mask_b, const Points2& points, const InteriorMotionOptions& options) {
  return ComputeFlow(image_a, mask_a, image_b, mask_b, options).At(points);
}

CarriedPoints CarryByFlow(const Points2& points, int count,
                          const std::function<cv::Mat(int)>& image,
                          const std::function<cv::Mat(int)>& mask,
                          const InteriorMotionOptions& options, int threads) {
  options.Check();
  CMOTION_CHECK_GE(count, 1);
  CarriedPoints out;
  out.points.resize(count);
  out.trusted.resize(count);
  const cv::Mat image0 = image(0), mask0 = mask(0);
  out.points[0] = points;
  out.trusted[0].assign(points.cols(), 0);
  for (Eigen::Index i = 0; i < points.cols(); ++i) {
    out.trusted[0][i] = InsideMask(mask0, points.col(i));
  }
  if (!options.chain) {
    ParallelFor(
        count - 1,
        [&](int k) {
          const cv::Mat image_k = image(k + 1), mask_k = mask(k + 1);
          Step(ComputeFlow(image0, mask0, image_k, mask_k, options), image0, image_k, mask_k,
               points, out.trusted[0], options, &out.points[k + 1], &out.trusted[k + 1]);
        },
        threads);
    return out;
  }
  // Chained: a few pairs' flows at a time side by side (the frames read
  // once each, in order), then the points stepped through them in order.
  const int window = 2 * ThreadCount(threads);
  std::vector<cv::Mat> images{image0}, masks{mask0};
  for (int first = 1; first < count; first += window) {
    const int last = std::min(count - 1, first + window - 1);
    images.resize(1);
    masks.resize(1);
    for (int t = first; t <= last; ++t) {
      images.push_back(image(t));
      masks.push_back(mask(t));
    }
    std::vector<Flow> flows(last - first + 1);
    ParallelFor(
        static_cast<int>(flows.size()),
        [&](int k) {
          flows[k] = ComputeFlow(images[k], masks[k], images[k + 1], masks[k + 1], options);
        },
        threads);
    for (int t = first; t <= last; ++t) {
      const int k = t - first;
      Step(flows[k], images[k], images[k + 1], masks[k + 1], out.points[t - 1], out.trusted[t - 1],
           options, &out.points[t], &out.trusted[t]);
    }
    images.front() = images.back();
    masks.front() = masks.back();
  }
  return out;
}

InteriorTargets::InteriorTargets(const TriangleMesh& mesh, const Points2& partners0,
                                 const Points2& synthesized0,
                                 const InteriorMotionOptions& options) {
  options.Check();
  const int n = mesh.boundary_handles;
  CMOTION_CHECK_GE(n, 3);
  CMOTION_CHECK_EQ(partners0.cols(), n);
  CMOTION_CHECK_EQ(synthesized0.cols(), n);
  contour_ = mesh.vertices.leftCols(n);
  for (int v = n; v < mesh.vertices.cols(); ++v) {
    if (DistanceToPolygon(contour_, mesh.vertices.col(v)) >= options.contour_margin) {
      vertices_.push_back(v);
    }
  }
  rest_.resize(2, static_cast<Eigen::Index>(vertices_.size()));
  for (std::size_t k = 0; k < vertices_.size(); ++k) rest_.col(k) = mesh.vertices.col(vertices_[k]);
  if (vertices_.empty()) return;
  in_reference_ = FitSubsampled(contour_, partners0).Apply(rest_);
  back_at_start_ = FitSubsampled(partners0, synthesized0).Apply(in_reference_);
}

Points2 InteriorTargets::At(const Points2& carried, const std::vector<char>& trusted,
                            const Points2& partners, const Points2& synthesized) const {
  CMOTION_CHECK_EQ(carried.cols(), rest_.cols());
  CMOTION_CHECK_EQ(trusted.size(), static_cast<std::size_t>(rest_.cols()));
  if (rest_.cols() == 0) return rest_;
  const Points2 back = FitSubsampled(partners, synthesized).Apply(carried);
  const Points2 outline = FitSubsampled(contour_, synthesized).Apply(rest_);
  Points2 out(2, rest_.cols());
  for (Eigen::Index k = 0; k < rest_.cols(); ++k) {
    out.col(k) = trusted[k] ? Eigen::Vector2d(rest_.col(k) + back.col(k) - back_at_start_.col(k))
                            : Eigen::Vector2d(outline.col(k));
  }
  return out;
}

}  // namespace cmotion
