// The outer boundary of the person in a mask, and arc-length resampling.
//
// Convention: the contour is the outline of the largest 8-connected
// foreground component (smaller blobs and specks dropped, holes ignored),
// through the boundary pixels' centres moved half a pixel outward, lightly
// smoothed. It runs clockwise as seen on screen (positive shoelace area in
// image coordinates, y down) and starts at its topmost point (leftmost of
// ties): for a standing person, the top of the head.
#pragma once

#include <string>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "cmotion/core/types.h"

namespace cmotion {

struct ContourOptions {
  /// Number of points after uniform arc-length resampling.
  int points = 200;
  /// Gaussian smoothing of the raw boundary, in raw points (~pixels); 0: none.
  double smoothing_sigma = 1.0;
  /// Smallest foreground component taken as a person, in pixels.
  int min_area = 30;
  void Check() const;
};

/// The outline of the largest foreground component of `mask` (CV_8UC1,
/// foreground > 127), unresampled: one point per boundary pixel. Throws
/// InputError naming `source` when the mask has no component of min_area.
Contour ExtractBoundary(const cv::Mat& mask, const ContourOptions& options,
                        const std::string& source = "mask");

/// `ExtractBoundary` resampled to options.points points.
Contour ExtractContour(const cv::Mat& mask, const ContourOptions& options = {},
                       const std::string& source = "mask");

/// Uniform arc-length resampling of the closed polygon `polygon` to `n`
/// points, the first at polygon's first point.
Contour ResampleClosed(const Contour& polygon, int n);

/// The closed polygon's points averaged along it with a Gaussian of `sigma`
/// points (radius 3 sigma, at most n / 2 - 1); unchanged for sigma <= 0 or
/// fewer than 5 points.
Contour SmoothClosed(const Contour& raw, double sigma);

/// Perimeter of the closed polygon.
double Perimeter(const Contour& polygon);

/// Vertical extent (largest minus smallest y) of the points.
double ContourHeight(const Contour& polygon);

/// Twice the signed area (shoelace) of the closed polygon; positive for the
/// convention above.
double SignedArea2(const Contour& polygon);

/// Cumulative arc length at each vertex (0 at the first), n values.
Eigen::VectorXd ArcLengths(const Contour& polygon);

/// The point at arc length `s` (taken modulo the perimeter) along the closed
/// polygon with cumulative arc lengths `arc` (from ArcLengths).
Eigen::Vector2d PointAtArc(const Contour& polygon, const Eigen::VectorXd& arc, double s);

/// The nearest point to `q` on the closed polygon, searching the segments
/// that start at vertices first..first+count-1 (cyclic; count = n: all).
/// Returns its arc length; `*distance` gets the distance when not null.
double ProjectToPolygon(const Contour& polygon, const Eigen::VectorXd& arc,
                        const Eigen::Vector2d& q, int first, int count, double* distance = nullptr);

/// The tangent of every point of the closed contour `points` as the chord
/// from point i − span to point i + span (2 by n, not normalized).
Points2 ChordTangents(const Contour& points, int span);

/// Each vertex's width: how far the ray from it along the inward normal (the
/// chord over +-span vertices turned a quarter, towards the side where
/// `mask`, CV_8UC1, is set 1.5 px in) runs before it leaves the mask, in
/// pixels, to within 0.5. 0 where neither side is inside.
Eigen::VectorXd InwardWidths(const Contour& polygon, const cv::Mat& mask, int span = 3);

/// Fills the closed polygon into a CV_8UC1 0/255 mask of `size`: the pixels
/// whose centre has a non-zero winding number, so a polygon that overlaps
/// itself with one orientation (an arm carried over the body) is filled as
/// the union of its loops, as the deformed mesh covers them.
cv::Mat RasterizeContour(const Contour& polygon, const cv::Size& size);

}  // namespace cmotion
