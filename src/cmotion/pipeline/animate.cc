#include "cmotion/pipeline/animate.h"

#include <chrono>
#include <cmath>

#include <opencv2/imgproc.hpp>
#include <opencv2/photo.hpp>

#include "cmotion/contour/contour.h"
#include "cmotion/core/check.h"
#include "cmotion/core/error.h"
#include "cmotion/io/image_io.h"
#include "cmotion/manifold/contour_manifold.h"
#include "cmotion/match/correspondence.h"
#include "cmotion/match/trajectories.h"
#include "cmotion/render/arap.h"
#include "cmotion/render/mesh.h"
#include "cmotion/render/texture.h"

namespace cmotion {
namespace {

using Clock = std::chrono::steady_clock;
double Since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

double Height(const Contour& c) { return c.row(1).maxCoeff() - c.row(1).minCoeff(); }

}  // namespace

void AnimateOptions::Check() const {
  CMOTION_CHECK(points >= 8 && points <= 5000) << "AnimateOptions.points";
  CMOTION_CHECK(supersample >= 1 && supersample <= 8) << "AnimateOptions.supersample";
}

cv::Mat InpaintBackground(const cv::Mat& photo_bgr, const cv::Mat& mask) {
  cv::Mat grown, out;
  cv::dilate(mask, grown, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(9, 9)));
  cv::inpaint(photo_bgr, grown, out, 5, cv::INPAINT_TELEA);
  return out;
}

AnimateResult Animate(const cv::Mat& photo, const cv::Mat& photo_mask,
                      const std::vector<cv::Mat>& reference, const AnimateOptions& options,
                      const std::function<void(int, int)>& progress) {
  options.Check();
  CMOTION_CHECK(photo.type() == CV_8UC3 || photo.type() == CV_8UC4);
  CMOTION_CHECK(photo_mask.type() == CV_8UC1 && photo_mask.size() == photo.size());
  if (reference.size() < 2) throw InputError("--reference", "needs at least two frames");
  AnimateResult result;
  ContourOptions co;
  co.points = options.points;

  auto t0 = Clock::now();
  const Contour s1 = ExtractContour(photo_mask, co, "photo mask");
  std::vector<Contour> m;
  for (std::size_t t = 0; t < reference.size(); ++t) {
    m.push_back(ExtractContour(reference[t], co, "reference frame " + std::to_string(t)));
  }
  result.timings.contours = Since(t0);

  // Reference trajectories from M_0's samples, and the photo's contour
  // matched onto M_0 (eq. 1-4 and the final alignment).
  t0 = Clock::now();
  const std::vector<Points2> chained = ChainTrajectories(m, {}, ChainMode::kOwnSamples);
  const Correspondence photo_to_ref = Correspond(s1, m[0]);
  result.timings.correspondence = Since(t0);

  t0 = Clock::now();
  std::vector<Points2> traj = chained;
  if (options.use_manifold && chained.size() >= 3) {
    traj = ContourManifold(chained, {}).back_projected();
  }
  result.timings.manifold = Since(t0);

  // Each photo point's partner on M_0 as a fractional sample index.
  const Eigen::VectorXd arc0 = ArcLengths(m[0]);
  const double perimeter0 = Perimeter(m[0]);
  const int n_ref = static_cast<int>(m[0].cols());
  std::vector<std::pair<int, double>> partner(s1.cols());
  for (Eigen::Index i = 0; i < s1.cols(); ++i) {
    const double f = photo_to_ref.target_arc(i) / perimeter0 * n_ref;
    const int j = static_cast<int>(std::floor(f)) % n_ref;
    partner[i] = {j, f - std::floor(f)};
  }
  const double ratio = Height(s1) / std::max(1.0, Height(m[0]));

  t0 = Clock::now();
  const TriangleMesh mesh = TriangulateContour(s1);
  std::vector<int> handles(mesh.boundary_handles);
  for (int i = 0; i < mesh.boundary_handles; ++i) handles[i] = i;
  const ArapDeformer arap(mesh, handles);
  result.timings.mesh = Since(t0);

  t0 = Clock::now();
  cv::Mat photo_bgr;
  if (photo.channels() == 4)
    cv::cvtColor(photo, photo_bgr, cv::COLOR_BGRA2BGR);
  else
    photo_bgr = photo;
  cv::Mat background;
  switch (options.background) {
    case BackgroundMode::kInpaint:
      background = InpaintBackground(photo_bgr, photo_mask);
      break;
    case BackgroundMode::kOriginal:
      background = photo_bgr;
      break;
    case BackgroundMode::kColour:
      background = cv::Mat(photo.size(), CV_8UC3, options.colour);
      break;
    case BackgroundMode::kTransparent:
      break;
  }
  TextureOptions to;
  to.supersample = options.supersample;
  const int frames = static_cast<int>(traj.size());
  for (int t = 0; t < frames; ++t) {
    Points2 targets(2, s1.cols());
    for (Eigen::Index i = 0; i < s1.cols(); ++i) {
      const auto [j, f] = partner[i];
      const int j1 = (j + 1) % n_ref;
      const Eigen::Vector2d pt = (1 - f) * traj[t].col(j) + f * traj[t].col(j1);
      const Eigen::Vector2d p0 = (1 - f) * traj[0].col(j) + f * traj[0].col(j1);
      targets.col(i) = s1.col(i) + ratio * (pt - p0);
    }
    const Points2 vertices = t == 0 ? mesh.vertices : arap.Solve(targets);
    const cv::Mat person = RenderTexture(photo_bgr, mesh, vertices, photo.size(), to);
    cv::Mat alpha;
    cv::extractChannel(person, alpha, 3);
    result.masks.push_back(alpha > 127);
    if (options.background == BackgroundMode::kTransparent) {
      result.frames.push_back(person);
    } else {
      cv::Mat frame;
      cv::cvtColor(CompositeOver(person, background), frame, cv::COLOR_BGR2BGRA);
      result.frames.push_back(frame);
    }
    if (progress) progress(t + 1, frames);
  }
  result.timings.frames = Since(t0);
  return result;
}

}  // namespace cmotion
