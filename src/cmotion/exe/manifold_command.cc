// cmotion manifold: the paper's Fig. 5 for a reference motion — trajectories
// in (x, y, t), the OLPP embedding, and the back-projected trajectories.
#include <algorithm>
#include <cmath>
#include <iostream>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include "cmotion/contour/contour.h"
#include "cmotion/core/error.h"
#include "cmotion/core/progress.h"
#include "cmotion/exe/cli_util.h"
#include "cmotion/exe/commands.h"
#include "cmotion/io/atomic_output.h"
#include "cmotion/io/frame_folder.h"
#include "cmotion/io/image_io.h"
#include "cmotion/io/video_io.h"
#include "cmotion/manifold/contour_manifold.h"
#include "cmotion/match/trajectories.h"

namespace cmotion {
namespace {

constexpr int kPanel = 420;

// The panels' top (title) and bottom (legend) bands.
constexpr int kTitle = 30, kLegend = 44;

// The colour of contour point i of n: from orange (point 0, the top) round
// to blue.
cv::Scalar PointColour(int i, int n) {
  const double hue = 255.0 * i / n;
  return cv::Scalar(hue, 120, 255 - hue);
}

// Oblique view of (x, y, t): t recedes up and to the right by `step` x and
// step / 2 y per frame; the points' box scaled to fit the rest.
struct Oblique {
  Eigen::Vector2d origin;
  double scale, step;
  double top;
  cv::Point2d operator()(const Eigen::Vector2d& p, int t) const {
    return {(p.x() - origin.x()) * scale + step * t + 20,
            (p.y() - origin.y()) * scale - 0.5 * step * t + top};
  }
};

void DrawTrajectories(cv::Mat& panel, const std::vector<Points2>& traj, const char* title) {
  const int m = static_cast<int>(traj.size()), n = static_cast<int>(traj[0].cols());
  Eigen::Vector2d lo = traj[0].rowwise().minCoeff(), hi = traj[0].rowwise().maxCoeff();
  for (const Points2& p : traj) {
    lo = lo.cwiseMin(p.rowwise().minCoeff());
    hi = hi.cwiseMax(p.rowwise().maxCoeff());
  }
  // Every frame in the panel: the time axis takes at most a third of it.
  const double room = kPanel - 40.0, height = kPanel - kTitle - kLegend - 10.0;
  const double step = std::min(6.0, room / 3 / std::max(1, m - 1));
  const double scale = std::min((room - step * (m - 1)) / std::max(1.0, hi.x() - lo.x()),
                                (height - 0.5 * step * (m - 1)) / std::max(1.0, hi.y() - lo.y()));
  const Oblique Oblique{lo, scale, step, kTitle + 0.5 * step * (m - 1)};
  for (int i = 0; i < n; i += std::max(1, n / 60)) {
    for (int t = 0; t + 1 < m; ++t) {
      cv::line(panel, Oblique(traj[t].col(i), t), Oblique(traj[t + 1].col(i), t + 1),
               PointColour(i, n), 1, cv::LINE_AA);
    }
  }
  for (int t : {0, m - 1}) {
    for (int i = 0; i < n; ++i) {
      cv::line(panel, Oblique(traj[t].col(i), t), Oblique(traj[t].col((i + 1) % n), t),
               cv::Scalar(40, 40, 40), 1, cv::LINE_AA);
    }
  }
  cv::putText(panel, title, {10, 20}, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 0, 0), 1,
              cv::LINE_AA);
}

void DrawEmbedding(cv::Mat& panel, const ContourManifold& m) {
  const Eigen::MatrixXd& y = m.embedding();
  if (y.rows() < 2) return;
  const Eigen::Vector2d lo(y.row(0).minCoeff(), y.row(1).minCoeff());
  const Eigen::Vector2d hi(y.row(0).maxCoeff(), y.row(1).maxCoeff());
  const Eigen::Vector2d span = (hi - lo).cwiseMax(1e-9);
  const double width = kPanel - 60.0, height = kPanel - kTitle - kLegend - 20.0;
  auto at = [&](int node) {
    return cv::Point2d(40 + (y(0, node) - lo.x()) / span.x() * width,
                       kTitle + 10 + height - (y(1, node) - lo.y()) / span.y() * height);
  };
  // Axes along the left and bottom edges.
  const cv::Point origin(30, kTitle + 10 + static_cast<int>(height) + 6);
  cv::arrowedLine(panel, origin, origin + cv::Point(static_cast<int>(width) + 14, 0),
                  cv::Scalar(120, 120, 120), 1, cv::LINE_AA, 0, 0.02);
  cv::arrowedLine(panel, origin, origin - cv::Point(0, static_cast<int>(height) + 14),
                  cv::Scalar(120, 120, 120), 1, cv::LINE_AA, 0, 0.02);
  cv::putText(panel, "y1", origin + cv::Point(static_cast<int>(width) - 4, -6),
              cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(80, 80, 80), 1, cv::LINE_AA);
  cv::putText(panel, "y2", origin + cv::Point(6, -static_cast<int>(height) - 2),
              cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(80, 80, 80), 1, cv::LINE_AA);
  const int frames = m.frames(), n = m.points();
  // Each contour point's manifold: its embedding through time.
  for (int i = 0; i < n; i += std::max(1, n / 40)) {
    for (int t = 0; t + 1 < frames; ++t) {
      cv::line(panel, at(t * n + i), at((t + 1) * n + i), PointColour(i, n), 1, cv::LINE_AA);
    }
  }
  cv::putText(panel, "(b) OLPP embedding, y1 vs y2", {10, 20}, cv::FONT_HERSHEY_SIMPLEX, 0.5,
              cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
}

// The reference's masks, their contours of `points` points chained into
// trajectories of their own samples.
std::vector<Points2> ReferenceTrajectories(const std::string& reference, int points, bool quiet) {
  const MaskSequence masks = ReadMaskFolder(reference);
  if (masks.masks.size() < 2) throw InputError(reference, "needs at least two masks");
  ContourOptions co;
  co.points = points;
  std::vector<Contour> contours;
  for (std::size_t k = 0; k < masks.masks.size(); ++k) {
    contours.push_back(
        ExtractContour(masks.masks[k], co, reference + "/" + MaskName(masks.indices[k])));
  }
  Progress progress("correspondence", static_cast<int>(contours.size()), quiet);
  std::vector<Points2> traj = ChainTrajectories(contours, {}, ChainMode::kOwnSamples);
  progress.Finish();
  return traj;
}

// Fig. 5: the three panels side by side, a legend below them.
cv::Mat DrawFigure(const std::vector<Points2>& traj, const ContourManifold& manifold) {
  cv::Mat canvas(kPanel, 3 * kPanel, CV_8UC3, cv::Scalar(255, 255, 255));
  cv::Mat a = canvas(cv::Rect(0, 0, kPanel, kPanel)),
          b = canvas(cv::Rect(kPanel, 0, kPanel, kPanel)),
          c = canvas(cv::Rect(2 * kPanel, 0, kPanel, kPanel));
  DrawTrajectories(a, traj, "(a) trajectories in (x, y, t)");
  DrawEmbedding(b, manifold);
  DrawTrajectories(c, manifold.back_projected(), "(c) back-projected trajectories");
  const int n = manifold.points();
  DrawLegend(&canvas, canvas.cols, {10, kPanel - kLegend + 4},
             {{PointColour(0, n), "a contour point's path: point 0 (the top)"},
              {PointColour(n / 2, n), "point n/2"},
              {PointColour(n - 1, n), "point n-1, round the contour"},
              {cv::Scalar(40, 40, 40),
               "(a), (c): the first and last frames' contours; time "
               "recedes up and to the right"}});
  return canvas;
}

// --json: the embedding, the back-projection and the fit's numbers.
nlohmann::json ManifoldJson(const ContourManifold& manifold) {
  nlohmann::json back = nlohmann::json::array();
  for (const Points2& p : manifold.back_projected()) {
    nlohmann::json frame = nlohmann::json::array();
    for (Eigen::Index i = 0; i < p.cols(); ++i) frame.push_back({p(0, i), p(1, i)});
    back.push_back(frame);
  }
  nlohmann::json embedding = nlohmann::json::array();
  for (Eigen::Index r = 0; r < manifold.embedding().rows(); ++r) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index q = 0; q < manifold.embedding().cols(); ++q)
      row.push_back(manifold.embedding()(r, q));
    embedding.push_back(row);
  }
  const Eigen::VectorXd& objective = manifold.olpp().objective;
  return {{"frames", manifold.frames()},
          {"points", manifold.points()},
          {"kappa", manifold.kappa()},
          {"objective", std::vector<double>(objective.data(), objective.data() + objective.size())},
          {"embedding", embedding},
          {"back_projected", back}};
}

}  // namespace

int RunManifold(int argc, char** argv) {
  CLI::App app(
      "The contour manifold of a reference motion (paper Fig. 5): (a) contour-point "
      "trajectories in (x, y, t), (b) their OLPP embedding, (c) the back-projected "
      "trajectories.",
      "cmotion manifold");
  std::string reference, output, feature = "window";
  int points = 200, dims = 6;
  bool quiet = false;
  bool json = false, force = false;
  app.add_option("--reference", reference, "folder of masks (mask_NNNN.png, or any images)")
      ->required();
  app.add_option("--output", output, "picture to write (.png)")->required();
  app.add_option("--points", points, "contour points")->capture_default_str();
  app.add_option("--dims", dims, "embedding dimension k")->capture_default_str();
  app.add_option("--feature", feature, "node features: window or literal (x, y, t)")
      ->capture_default_str();
  app.add_flag("--json", json, "print the embedding and the back-projection as JSON");
  app.add_flag("--force", force, kForceHelp);
  app.add_flag("--quiet,-q", quiet, "no progress bar");
  int exit_code = 0;
  if (ParseOrExit(app, argc, argv, &exit_code)) return exit_code;
  if (points < 8 || points > 5000) throw InputError("--points", "must be 8..5000");
  if (dims < 1 || dims > 64) throw InputError("--dims", "must be 1..64");
  if (feature != "window" && feature != "literal") {
    throw InputError("--feature", "expected window or literal, got '" + feature + "'");
  }
  if (IsVideoPath(reference)) {
    throw InputError(reference,
                     "is a video: extract the person's masks first with "
                     "`cmotion silhouettes --input VIDEO --track X,Y --output DIR`");
  }
  CheckOutputFile(output, {reference}, force);
  const std::vector<Points2> traj = ReferenceTrajectories(reference, points, quiet);
  ContourManifoldOptions mo;
  mo.dims = dims;
  mo.feature = feature == "literal" ? FeatureMap::kLiteral : FeatureMap::kWindow;
  const ContourManifold manifold(traj, mo);
  const cv::Mat canvas = DrawFigure(traj, manifold);
  WriteMarkedPng(output, canvas);
  if (json) std::cout << ManifoldJson(manifold).dump() << "\n";
  return 0;
}

}  // namespace cmotion
