// cmotion manifold: the paper's Fig. 5 for a reference motion — trajectories
// in (x, y, t), the OLPP embedding, and the back-projected trajectories.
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

// Oblique view of (x, y, t): t recedes up and to the right.
cv::Point2d Oblique(const Eigen::Vector2d& p, int t, double scale, const Eigen::Vector2d& origin) {
  return {(p.x() - origin.x()) * scale + 6.0 * t + 20,
          (p.y() - origin.y()) * scale - 3.0 * t + 120};
}

void DrawTrajectories(cv::Mat& panel, const std::vector<Points2>& traj, const char* title) {
  const int m = static_cast<int>(traj.size()), n = static_cast<int>(traj[0].cols());
  Eigen::Vector2d lo = traj[0].rowwise().minCoeff(), hi = traj[0].rowwise().maxCoeff();
  for (const Points2& p : traj) {
    lo = lo.cwiseMin(p.rowwise().minCoeff());
    hi = hi.cwiseMax(p.rowwise().maxCoeff());
  }
  const double scale = 0.55 * kPanel / std::max(1.0, (hi - lo).maxCoeff());
  for (int i = 0; i < n; i += std::max(1, n / 60)) {
    for (int t = 0; t + 1 < m; ++t) {
      const double hue = 255.0 * i / n;
      cv::line(panel, Oblique(traj[t].col(i), t, scale, lo),
               Oblique(traj[t + 1].col(i), t + 1, scale, lo), cv::Scalar(hue, 120, 255 - hue), 1,
               cv::LINE_AA);
    }
  }
  for (int t : {0, m - 1}) {
    for (int i = 0; i < n; ++i) {
      cv::line(panel, Oblique(traj[t].col(i), t, scale, lo),
               Oblique(traj[t].col((i + 1) % n), t, scale, lo), cv::Scalar(40, 40, 40), 1,
               cv::LINE_AA);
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
  auto at = [&](int node) {
    return cv::Point2d(30 + (y(0, node) - lo.x()) / span.x() * (kPanel - 60),
                       kPanel - 30 - (y(1, node) - lo.y()) / span.y() * (kPanel - 60));
  };
  const int frames = m.frames(), n = m.points();
  // Each contour point's manifold: its embedding through time.
  for (int i = 0; i < n; i += std::max(1, n / 40)) {
    for (int t = 0; t + 1 < frames; ++t) {
      const double hue = 255.0 * i / n;
      cv::line(panel, at(t * n + i), at((t + 1) * n + i), cv::Scalar(hue, 120, 255 - hue), 1,
               cv::LINE_AA);
    }
  }
  cv::putText(panel, "(b) OLPP embedding, y1 vs y2", {10, 20}, cv::FONT_HERSHEY_SIMPLEX, 0.5,
              cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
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
  bool json = false;
  app.add_option("--reference", reference, "folder of masks (mask_NNNN.png, or any images)")
      ->required();
  app.add_option("--output", output, "picture to write (.png)")->required();
  app.add_option("--points", points, "contour points")->capture_default_str();
  app.add_option("--dims", dims, "embedding dimension k")->capture_default_str();
  app.add_option("--feature", feature, "node features: window or literal (x, y, t)")
      ->capture_default_str();
  app.add_flag("--json", json, "print the embedding and the back-projection as JSON");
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
  CheckOutputFile(output, {reference});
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
  const std::vector<Points2> traj = ChainTrajectories(contours, {}, ChainMode::kOwnSamples);
  progress.Finish();
  ContourManifoldOptions mo;
  mo.dims = dims;
  mo.feature = feature == "literal" ? FeatureMap::kLiteral : FeatureMap::kWindow;
  const ContourManifold manifold(traj, mo);

  cv::Mat canvas(kPanel, 3 * kPanel, CV_8UC3, cv::Scalar(255, 255, 255));
  cv::Mat a = canvas(cv::Rect(0, 0, kPanel, kPanel)),
          b = canvas(cv::Rect(kPanel, 0, kPanel, kPanel)),
          c = canvas(cv::Rect(2 * kPanel, 0, kPanel, kPanel));
  DrawTrajectories(a, traj, "(a) trajectories in (x, y, t)");
  DrawEmbedding(b, manifold);
  DrawTrajectories(c, manifold.back_projected(), "(c) back-projected trajectories");
  WritePng(output, canvas);
  if (json) {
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
    std::cout << nlohmann::json{{"frames", manifold.frames()},
                                {"points", manifold.points()},
                                {"kappa", manifold.kappa()},
                                {"objective",
                                 std::vector<double>(manifold.olpp().objective.data(),
                                                     manifold.olpp().objective.data() +
                                                         manifold.olpp().objective.size())},
                                {"embedding", embedding},
                                {"back_projected", back}}
                     .dump()
              << "\n";
  }
  return 0;
}

}  // namespace cmotion
