#include "cmotion/contour/contour.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "cmotion/core/check.h"
#include "cmotion/core/error.h"

namespace cmotion {
Contour SmoothClosed(const Contour& raw, double sigma) {
  const int n = static_cast<int>(raw.cols());
  if (sigma <= 0 || n < 5) return raw;
  const int radius = std::min(n / 2 - 1, static_cast<int>(std::ceil(3 * sigma)));
  std::vector<double> w(2 * radius + 1);
  double total = 0;
  for (int k = -radius; k <= radius; ++k) {
    w[k + radius] = std::exp(-0.5 * k * k / (sigma * sigma));
    total += w[k + radius];
  }
  // The contour with `radius` points of each end wrapped onto the other, so
  // that the taps need no index arithmetic.
  Contour padded(2, n + 2 * radius);
  padded.middleCols(radius, n) = raw;
  padded.leftCols(radius) = raw.rightCols(radius);
  padded.rightCols(radius) = raw.leftCols(radius);
  Contour out(2, n);
  for (int i = 0; i < n; ++i) {
    Eigen::Vector2d acc = Eigen::Vector2d::Zero();
    for (int k = 0; k <= 2 * radius; ++k) acc += w[k] * padded.col(i + k);
    out.col(i) = acc / total;
  }
  return out;
}

void ContourOptions::Check() const {
  CMOTION_CHECK(points >= 8 && points <= 100000) << "ContourOptions.points = " << points;
  CMOTION_CHECK(smoothing_sigma >= 0) << "ContourOptions.smoothing_sigma";
  CMOTION_CHECK(min_area >= 1) << "ContourOptions.min_area";
}

double Perimeter(const Contour& p) {
  double total = 0;
  const int n = static_cast<int>(p.cols());
  for (int i = 0; i < n; ++i) total += (p.col((i + 1) % n) - p.col(i)).norm();
  return total;
}

double ContourHeight(const Contour& p) { return p.row(1).maxCoeff() - p.row(1).minCoeff(); }

double SignedArea2(const Contour& p) {
  double a = 0;
  const int n = static_cast<int>(p.cols());
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    a += p(0, i) * p(1, j) - p(0, j) * p(1, i);
  }
  return a;
}

Eigen::VectorXd ArcLengths(const Contour& p) {
  const int n = static_cast<int>(p.cols());
  Eigen::VectorXd arc(n);
  double s = 0;
  for (int i = 0; i < n; ++i) {
    arc(i) = s;
    s += (p.col((i + 1) % n) - p.col(i)).norm();
  }
  return arc;
}

Eigen::Vector2d PointAtArc(const Contour& p, const Eigen::VectorXd& arc, double s) {
  const int n = static_cast<int>(p.cols());
  const double perimeter = arc(n - 1) + (p.col(0) - p.col(n - 1)).norm();
  s = std::fmod(s, perimeter);
  if (s < 0) s += perimeter;
  // Last vertex whose arc length is <= s.
  const int i = static_cast<int>(std::upper_bound(arc.data(), arc.data() + n, s) - arc.data()) - 1;
  const int j = (i + 1) % n;
  const double seg_end = j == 0 ? perimeter : arc(j);
  const double len = seg_end - arc(i);
  const double f = len > 1e-12 ? (s - arc(i)) / len : 0.0;
  return (1 - f) * p.col(i) + f * p.col(j);
}

double ProjectToPolygon(const Contour& p, const Eigen::VectorXd& arc, const Eigen::Vector2d& q,
                        int first, int count, double* distance) {
  const int n = static_cast<int>(p.cols());
  count = std::min(count, n);
  const double perimeter = arc(n - 1) + (p.col(0) - p.col(n - 1)).norm();
  double best_d2 = std::numeric_limits<double>::infinity(), best_s = 0;
  for (int k = 0; k < count; ++k) {
    const int i = ((first + k) % n + n) % n;
    const int j = (i + 1) % n;
    const Eigen::Vector2d a = p.col(i), ab = p.col(j) - a;
    const double len2 = ab.squaredNorm();
    const double f = len2 > 1e-24 ? std::clamp((q - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    const double d2 = (a + f * ab - q).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      best_s = arc(i) + f * std::sqrt(len2);
    }
  }
  if (distance != nullptr) *distance = std::sqrt(best_d2);
  return std::fmod(best_s, perimeter);
}

Contour ResampleClosed(const Contour& polygon, int n) {
  CMOTION_CHECK_GE(polygon.cols(), 3);
  CMOTION_CHECK_GE(n, 3);
  const Eigen::VectorXd arc = ArcLengths(polygon);
  const double perimeter = Perimeter(polygon);
  CMOTION_CHECK_GT(perimeter, 0);
  Contour out(2, n);
  for (int k = 0; k < n; ++k) out.col(k) = PointAtArc(polygon, arc, perimeter * k / n);
  return out;
}

Contour ExtractBoundary(const cv::Mat& mask, const ContourOptions& options,
                        const std::string& source) {
  options.Check();
  CMOTION_CHECK_EQ(mask.type(), CV_8UC1);
  cv::Mat thresholded;
  cv::threshold(mask, thresholded, 127, 255, cv::THRESH_BINARY);
  // Labelling and tracing run on the box around every foreground pixel
  // only: a person is a small part of a frame.
  const cv::Rect box = cv::boundingRect(thresholded);
  if (box.empty()) throw InputError(source, "mask is empty (no foreground pixel > 127)");
  const cv::Mat binary = thresholded(box);
  cv::Mat labels, stats, centroids;
  const int count = cv::connectedComponentsWithStats(binary, labels, stats, centroids, 8, CV_32S);
  int best = -1, best_area = 0;
  for (int k = 1; k < count; ++k) {
    const int area = stats.at<int>(k, cv::CC_STAT_AREA);
    if (area > best_area) best_area = area, best = k;
  }
  CMOTION_CHECK_GE(best, 1) << "a non-empty box holds a component";
  if (best_area < options.min_area) {
    throw InputError(source, "largest foreground region has " + std::to_string(best_area) +
                                 " pixels, fewer than " + std::to_string(options.min_area));
  }
  // Pad by one pixel so the outline of a region touching the border closes.
  cv::Mat component = labels == best;
  cv::Mat padded;
  cv::copyMakeBorder(component, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, cv::Scalar(0));
  std::vector<std::vector<cv::Point>> outlines;
  cv::findContours(padded, outlines, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  CMOTION_CHECK(!outlines.empty());
  const auto& outline =
      *std::max_element(outlines.begin(), outlines.end(),
                        [](const auto& a, const auto& b) { return a.size() < b.size(); });
  if (outline.size() < 4) {
    throw InputError(source, "foreground region is too thin to have an outline");
  }
  const int n = static_cast<int>(outline.size());
  Contour raw(2, n);
  for (int i = 0; i < n; ++i) {
    // Undo the padding and the box; pixel (x, y) has its centre at
    // (x + 0.5, y + 0.5).
    raw(0, i) = outline[i].x - 1 + box.x + 0.5;
    raw(1, i) = outline[i].y - 1 + box.y + 0.5;
  }
  if (SignedArea2(raw) < 0) raw = raw.rowwise().reverse().eval();
  Contour smooth = SmoothClosed(raw, options.smoothing_sigma);
  // Move half a pixel outward, onto the edge between foreground and
  // background: with positive area in y-down coordinates (clockwise on
  // screen) the outward normal of the tangent (dx, dy) is (dy, -dx).
  Contour edge(2, n);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d tangent = smooth.col((i + 1) % n) - smooth.col((i + n - 1) % n);
    const double len = tangent.norm();
    const Eigen::Vector2d normal = len > 1e-9
                                       ? Eigen::Vector2d(tangent.y() / len, -tangent.x() / len)
                                       : Eigen::Vector2d::Zero();
    edge.col(i) = smooth.col(i) + 0.5 * normal;
  }
  // Start at the topmost point (leftmost of ties).
  int start = 0;
  for (int i = 1; i < n; ++i) {
    if (edge(1, i) < edge(1, start) - 1e-9 ||
        (std::abs(edge(1, i) - edge(1, start)) <= 1e-9 && edge(0, i) < edge(0, start))) {
      start = i;
    }
  }
  Contour out(2, n);
  for (int i = 0; i < n; ++i) out.col(i) = edge.col((start + i) % n);
  return out;
}

Contour ExtractContour(const cv::Mat& mask, const ContourOptions& options,
                       const std::string& source) {
  return ResampleClosed(ExtractBoundary(mask, options, source), options.points);
}

Points2 ChordTangents(const Contour& points, int span) {
  const int n = static_cast<int>(points.cols());
  CMOTION_CHECK(n >= 1 && span >= 1);
  span %= n;
  Points2 tangents(2, n);
  for (int i = 0; i < n; ++i)
    tangents.col(i) = points.col((i + span) % n) - points.col((i + n - span) % n);
  return tangents;
}

Eigen::VectorXd InwardWidths(const Contour& polygon, const cv::Mat& mask, int span) {
  CMOTION_CHECK(mask.type() == CV_8UC1) << "InwardWidths: an 8-bit mask";
  CMOTION_CHECK_GE(span, 1) << "InwardWidths: span";
  const int n = static_cast<int>(polygon.cols());
  // Pixel (x, y) covers [x, x + 1) x [y, y + 1).
  auto inside = [&](const Eigen::Vector2d& p) {
    const double x = std::floor(p.x()), y = std::floor(p.y());
    return x >= 0 && y >= 0 && x < mask.cols && y < mask.rows &&
           mask.at<uchar>(static_cast<int>(y), static_cast<int>(x)) != 0;
  };
  const double longest = std::hypot(mask.cols, mask.rows);
  Eigen::VectorXd width = Eigen::VectorXd::Zero(n);
  if (n <= 2) return width;
  const Points2 chords = ChordTangents(polygon, span);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d chord = chords.col(i);
    if (chord.norm() < 1e-9) continue;
    Eigen::Vector2d normal = Eigen::Vector2d(-chord.y(), chord.x()).normalized();
    const Eigen::Vector2d p = polygon.col(i);
    if (!inside(p + 1.5 * normal)) {
      normal = -normal;
      if (!inside(p + 1.5 * normal)) continue;
    }
    double d = 1.5;
    while (d < longest && inside(p + (d + 0.5) * normal)) d += 0.5;
    width(i) = d + 0.25;  // the ray left between d and d + 0.5
  }
  return width;
}

cv::Mat RasterizeContour(const Contour& polygon, const cv::Size& size) {
  cv::Mat mask(size, CV_8UC1, cv::Scalar(0));
  const int n = static_cast<int>(polygon.cols());
  if (n < 3) return mask;
  // Scanlines through the pixel centres (y + 0.5): each edge crossing a
  // scanline adds its direction (+1 down, -1 up) to the winding number from
  // its crossing on; pixels whose centre has a non-zero winding are filled.
  struct Crossing {
    double x;
    int dir;
  };
  std::vector<Crossing> crossings;
  // A crossing's first pixel column at or right of it, clamped to the image
  // before it is made an integer.
  auto column = [&](double x) {
    return static_cast<int>(std::ceil(std::clamp(x - 0.5, -1.0, 1.0 * size.width)));
  };
  const double h = size.height;
  const int top = static_cast<int>(std::floor(std::clamp(polygon.row(1).minCoeff() - 0.5, 0.0, h)));
  const int bottom = static_cast<int>(std::clamp(polygon.row(1).maxCoeff(), -1.0, h - 1));
  for (int y = top; y <= bottom; ++y) {
    const double yc = y + 0.5;
    crossings.clear();
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector2d a = polygon.col(i), b = polygon.col(i + 1 < n ? i + 1 : 0);
      // Half-open in y, so a vertex on the scanline is crossed once.
      if ((a.y() <= yc) == (b.y() <= yc)) continue;
      const double f = (yc - a.y()) / (b.y() - a.y());
      crossings.push_back({a.x() + f * (b.x() - a.x()), b.y() > a.y() ? 1 : -1});
    }
    std::sort(crossings.begin(), crossings.end(),
              [](const Crossing& p, const Crossing& q) { return p.x < q.x; });
    uchar* row = mask.ptr<uchar>(y);
    int winding = 0;
    for (std::size_t k = 0; k + 1 < crossings.size(); ++k) {
      winding += crossings[k].dir;
      if (winding == 0) continue;
      // Pixel centres x + 0.5 within [crossing k, crossing k + 1).
      const int x0 = std::max(0, column(crossings[k].x));
      const int x1 = std::min(size.width - 1, column(crossings[k + 1].x) - 1);
      for (int x = x0; x <= x1; ++x) row[x] = 255;
    }
  }
  return mask;
}

}  // namespace cmotion
