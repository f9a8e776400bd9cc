#include "cmotion/pipeline/perspective.h"

#include <algorithm>
#include <cmath>

#include "cmotion/core/check.h"

namespace cmotion {
namespace {

// The least-squares line y ≈ a + b x, and the fraction of y's variance it
// explains (R²; 0 when y does not vary).
struct Line {
  double a = 0, b = 0, r2 = 0;
};
Line FitLine(const std::vector<double>& x, const std::vector<double>& y) {
  const int m = static_cast<int>(y.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (int i = 0; i < m; ++i) sx += x[i], sy += y[i], sxx += x[i] * x[i], sxy += x[i] * y[i];
  const double det = m * sxx - sx * sx;
  Line line;
  line.b = det > 1e-12 ? (m * sxy - sx * sy) / det : 0.0;
  line.a = m > 0 ? (sy - line.b * sx) / m : 0.0;
  double total = 0, residual = 0;
  for (int i = 0; i < m; ++i) {
    total += (y[i] - sy / m) * (y[i] - sy / m);
    const double r = y[i] - line.a - line.b * x[i];
    residual += r * r;
  }
  line.r2 = total > 0 ? 1 - residual / total : 0.0;
  return line;
}

}  // namespace

void PerspectiveOptions::Check() const {
  CMOTION_CHECK(min_change >= 0) << "PerspectiveOptions.min_change";
  CMOTION_CHECK(min_fit >= 0 && min_fit <= 1) << "PerspectiveOptions.min_fit";
  CMOTION_CHECK(min_ground_drift >= 0) << "PerspectiveOptions.min_ground_drift";
}

PerspectiveTrend FitPerspective(const std::vector<Points2>& trajectories, double centre_x,
                                const PerspectiveOptions& options) {
  options.Check();
  const int frames = static_cast<int>(trajectories.size());
  CMOTION_CHECK_GE(frames, 2) << "FitPerspective: frames";
  const Points2& first = trajectories[0];
  const Eigen::Index n = first.cols();
  CMOTION_CHECK_GE(n, 3);
  // The person's depth relative to frame 0 is the inverse of their height
  // in the image; walking at a steady pace, it is a straight line in t. (A
  // squat or a raised arm changes the height too, but the feet stay where
  // they are: the gate below.)
  std::vector<double> frame(frames), depth(frames), lowest(frames);
  double height = 1;
  for (int t = 0; t < frames; ++t) {
    const Points2& p = trajectories[t];
    CMOTION_CHECK_EQ(p.cols(), n);
    lowest[t] = p.row(1).maxCoeff();
    const double h = std::max(1.0, lowest[t] - p.row(1).minCoeff());
    if (t == 0) height = h;
    frame[t] = t;
    depth[t] = height / h;
  }
  const Line line = FitLine(frame, depth);
  PerspectiveTrend trend;
  if (!(line.a > 0 && line.a + line.b * (frames - 1) > 0)) return trend;  // no trend to remove
  trend.fit = line.r2;
  trend.scale.resize(frames);
  for (int t = 0; t < frames; ++t) trend.scale[t] = line.a / (line.a + line.b * t);
  // A pinhole camera sees the whole scene scaled about its horizon as the
  // person's depth changes: the feet's lowest y = horizon + scale × (their
  // height under the horizon at frame 0), a line in the scale.
  const Line feet = FitLine(trend.scale, lowest);
  trend.centre = {centre_x, feet.a};
  trend.ground_drift = feet.b * (trend.scale[frames - 1] - 1) / height;
  // Depth: the line explains most of the change, and the feet move the way
  // the height does (up the image as the person shrinks into the distance,
  // down as they come closer); a squat, a bend or a raised arm does not
  // move them, a jump moves them without a change of height.
  const double change = trend.TotalChange();
  trend.applied =
      std::max(change, 1 / change) - 1 >= options.min_change && trend.fit >= options.min_fit &&
      (change < 1 ? -trend.ground_drift : trend.ground_drift) >= options.min_ground_drift;
  return trend;
}

Points2 RemovePerspective(const PerspectiveTrend& trend, int t, const Points2& points) {
  if (!trend.applied) return points;
  CMOTION_CHECK(t >= 0 && t < static_cast<int>(trend.scale.size())) << "frame " << t;
  return ((points.colwise() - trend.centre) / trend.scale[t]).colwise() + trend.centre;
}

Points2 RestorePerspective(const PerspectiveTrend& trend, int t, const Points2& points) {
  if (!trend.applied) return points;
  CMOTION_CHECK(t >= 0 && t < static_cast<int>(trend.scale.size())) << "frame " << t;
  return ((points.colwise() - trend.centre) * trend.scale[t]).colwise() + trend.centre;
}

}  // namespace cmotion
