#include "cmotion/pipeline/perspective.h"

#include <algorithm>
#include <cmath>

#include "cmotion/core/check.h"

namespace cmotion {
namespace {

// Least-squares line v ≈ a + b t over t = 0 … size − 1.
struct Line {
  double a = 0, b = 0;
};
Line FitLine(const std::vector<double>& v) {
  const int m = static_cast<int>(v.size());
  double st = 0, sv = 0, stt = 0, stv = 0;
  for (int t = 0; t < m; ++t) st += t, sv += v[t], stt += 1.0 * t * t, stv += t * v[t];
  const double det = m * stt - st * st;
  if (m < 2 || det <= 0) return {m > 0 ? sv / m : 0.0, 0.0};
  const double b = (m * stv - st * sv) / det;
  return {(sv - b * st) / m, b};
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
  auto height_of = [](const Points2& p) { return p.row(1).maxCoeff() - p.row(1).minCoeff(); };
  const double height = std::max(1.0, height_of(first));
  std::vector<double> depth(frames), lowest(frames);
  for (int t = 0; t < frames; ++t) {
    const Points2& p = trajectories[t];
    CMOTION_CHECK_EQ(p.cols(), n);
    depth[t] = height / std::max(1.0, height_of(p));
    lowest[t] = p.row(1).maxCoeff();
  }
  const Line line = FitLine(depth);
  PerspectiveTrend trend;
  const double last = line.a + line.b * (frames - 1);
  if (!(line.a > 0 && last > 0)) return trend;  // no trend to remove
  trend.total_change = line.a / last;
  // How much of the change in depth the line explains.
  double mean = 0, total = 0, residual = 0;
  for (double v : depth) mean += v / frames;
  for (int t = 0; t < frames; ++t) {
    total += (depth[t] - mean) * (depth[t] - mean);
    const double r = depth[t] - line.a - line.b * t;
    residual += r * r;
  }
  trend.fit = total > 0 ? 1 - residual / total : 0.0;
  trend.scale.resize(frames);
  for (int t = 0; t < frames; ++t) trend.scale[t] = line.a / (line.a + line.b * t);
  // A pinhole camera sees the whole scene scaled about its horizon as the
  // person's depth changes: the feet's lowest y = horizon + scale × (their
  // height under the horizon at frame 0), a line in the scale.
  double sk = 0, sy = 0, skk = 0, sky = 0;
  for (int t = 0; t < frames; ++t) {
    const double k = trend.scale[t];
    sk += k, sy += lowest[t], skk += k * k, sky += k * lowest[t];
  }
  const double det = frames * skk - sk * sk;
  const double below = det > 1e-12 ? (frames * sky - sk * sy) / det : 0.0;
  trend.centre = {centre_x, (sy - below * sk) / frames};
  trend.ground_drift = below * (trend.scale[frames - 1] - 1) / height;
  // Depth: the line explains most of the change, and the feet move the way
  // the height does (up the image as the person shrinks into the distance,
  // down as they come closer); a squat, a bend or a raised arm does not
  // move them, a jump moves them without a change of height.
  const bool shrinks = trend.total_change < 1;
  trend.applied = std::max(trend.total_change, 1 / trend.total_change) - 1 >= options.min_change &&
                  trend.fit >= options.min_fit &&
                  (shrinks ? -trend.ground_drift : trend.ground_drift) >= options.min_ground_drift;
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
