// cmotion correspond: the paper's Fig. 4 for two silhouettes, as a picture
// and as JSON.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include "cmotion/contour/contour.h"
#include "cmotion/core/error.h"
#include "cmotion/exe/cli_util.h"
#include "cmotion/exe/commands.h"
#include "cmotion/io/atomic_output.h"
#include "cmotion/io/image_io.h"
#include "cmotion/match/correspondence.h"

namespace cmotion {
namespace {

cv::Point ToCanvas(const Eigen::Vector2d& p, double scale) {
  return {static_cast<int>(std::lround(p.x() * scale)),
          static_cast<int>(std::lround(p.y() * scale))};
}

// The two contours described, with the colours just inside their outlines
// when their frames are given.
void DescribeBoth(const Contour& a, const Contour& b, const cv::Mat& mask_a, const cv::Mat& mask_b,
                  const std::string& path_a, const std::string& path_b,
                  const std::vector<std::string>& colour_paths, DescribedContour* da,
                  DescribedContour* db) {
  *da = Describe(a), *db = Describe(b);
  if (colour_paths.empty()) return;
  const cv::Mat frame_a = ReadImage(colour_paths[0]), frame_b = ReadImage(colour_paths[1]);
  CheckSameSize(mask_a, frame_a.size(), path_a);
  CheckSameSize(mask_b, frame_b.size(), path_b);
  da->appearance = ContourAppearance(a, frame_a);
  db->appearance = ContourAppearance(b, frame_b);
}

// Fig. 4: the two contours and their matches. The picture fits the two
// contours (a margin around their box), at twice their size up to 900 px
// tall, with a legend above them.
cv::Mat DrawCorrespondence(const Contour& a, const Contour& b, const Correspondence& c,
                           bool with_colours) {
  Eigen::Vector2d lo = a.rowwise().minCoeff().cwiseMin(b.rowwise().minCoeff());
  Eigen::Vector2d hi = a.rowwise().maxCoeff().cwiseMax(b.rowwise().maxCoeff());
  const double margin = 12;
  const double scale = std::clamp(900.0 / std::max(1.0, hi.y() - lo.y()), 1.0, 2.0);
  std::vector<LegendEntry> legend = {{cv::Scalar(200, 90, 20), "contour A (dot: point 0)"},
                                     {cv::Scalar(40, 160, 40), "contour B"},
                                     {cv::Scalar(150, 150, 150), "final match"},
                                     {cv::Scalar(40, 40, 230), "error-match, eq. 3"},
                                     {cv::Scalar(0, 150, 255), "its re-estimate, eq. 4"}};
  if (with_colours) legend.push_back({cv::Scalar(200, 40, 200), "crossed limbs"});
  const int width = std::max(420, static_cast<int>((hi.x() - lo.x()) * scale + 2 * margin));
  const int top = DrawLegend(nullptr, width, {8, 6}, legend) + 12;
  cv::Mat canvas(top + static_cast<int>((hi.y() - lo.y()) * scale + 2 * margin), width, CV_8UC3,
                 cv::Scalar(255, 255, 255));
  DrawLegend(&canvas, width, {8, 6}, legend);
  const Eigen::Vector2d offset = lo - Eigen::Vector2d(margin, margin + top) / scale;
  auto at = [&](const Eigen::Vector2d& p) { return ToCanvas(p - offset, scale); };
  for (int i = 0; i < a.cols(); ++i) {
    cv::line(canvas, at(a.col(i)), at(c.target_points.col(i)), cv::Scalar(150, 150, 150), 1,
             cv::LINE_AA);
  }
  for (int i = 0; i < a.cols(); ++i) {
    if (!c.error_match[i]) continue;
    if (c.assignment[i] >= 0) {
      cv::line(canvas, at(a.col(i)), at(b.col(c.assignment[i])), cv::Scalar(40, 40, 230), 1,
               cv::LINE_AA);
    }
    cv::line(canvas, at(a.col(i)), at(b.col(c.corrected[i])), cv::Scalar(0, 150, 255), 1,
             cv::LINE_AA);
  }
  for (int i = 0; i < a.cols(); ++i) {
    if (!c.swapped[i]) continue;
    cv::line(canvas, at(a.col(i)), at(c.target_points.col(i)), cv::Scalar(200, 40, 200), 1,
             cv::LINE_AA);
  }
  auto contour = [&](const Contour& k, const cv::Scalar& colour) {
    for (Eigen::Index i = 0; i < k.cols(); ++i) {
      cv::line(canvas, at(k.col(i)), at(k.col((i + 1) % k.cols())), colour, 2, cv::LINE_AA);
    }
    cv::circle(canvas, at(k.col(0)), 5, colour, -1, cv::LINE_AA);
  };
  contour(a, cv::Scalar(200, 90, 20));
  contour(b, cv::Scalar(40, 160, 40));
  return canvas;
}

// --json: the matches, error-matches, swapped points and the stages'
// indices.
nlohmann::json CorrespondenceJson(const Contour& a, const Correspondence& c) {
  nlohmann::json pairs = nlohmann::json::array(), errors = nlohmann::json::array(),
                 swapped = nlohmann::json::array();
  for (int i = 0; i < a.cols(); ++i) {
    pairs.push_back({a(0, i), a(1, i), c.target_points(0, i), c.target_points(1, i)});
    if (c.error_match[i]) errors.push_back(i);
    if (c.swapped[i]) swapped.push_back(i);
  }
  return {{"pairs", pairs},
          {"error_matches", errors},
          {"swapped", swapped},
          {"assignment", c.assignment},
          {"corrected", c.corrected},
          {"target_arc",
           std::vector<double>(c.target_arc.data(), c.target_arc.data() + c.target_arc.size())}};
}

}  // namespace

int RunCorrespond(int argc, char** argv) {
  CLI::App app(
      "Correspondence between two silhouettes (paper Fig. 4): contour A in blue, "
      "B in green, a grey line per final match, red lines for the error-matches "
      "of the assignment (eq. 3), orange for their re-estimates (eq. 4) and, with "
      "--colours, magenta for the final matches of two limbs found crossed (the back "
      "leg become the front one) and matched swapped.",
      "cmotion correspond");
  std::string path_a, path_b, output;
  int points = 200;
  bool json = false, force = false;
  app.add_option("A", path_a, "first mask (grey > 127, or an RGBA image's alpha)")->required();
  app.add_option("B", path_b, "second mask")->required();
  app.add_option("--output", output, "picture to write (.png)")->required();
  app.add_option("--points", points, "contour points")->capture_default_str();
  app.add_flag("--force", force, kForceHelp);
  std::vector<std::string> colour_paths;
  app.add_option("--colours", colour_paths,
                 "FRAME_A FRAME_B: the two masks' colour frames, when A and B are frames of one "
                 "video: the colours just inside the outline join the matching")
      ->expected(2);
  app.add_flag("--json", json,
               "print {\"pairs\": [[ax, ay, bx, by], ...], \"error_matches\": [i, ...], "
               "\"swapped\": [i, ...], ...} on stdout");
  int exit_code = 0;
  if (ParseOrExit(app, argc, argv, &exit_code)) return exit_code;
  if (points < 8 || points > 5000) throw InputError("--points", "must be 8..5000");
  std::vector<std::filesystem::path> inputs = {path_a, path_b};
  for (const std::string& p : colour_paths) inputs.push_back(p);
  CheckOutputFile(output, inputs, force);

  ContourOptions contour_options;
  contour_options.points = points;
  const cv::Mat mask_a = ReadMask(path_a), mask_b = ReadMask(path_b);
  const Contour a = ExtractContour(mask_a, contour_options, path_a);
  const Contour b = ExtractContour(mask_b, contour_options, path_b);
  DescribedContour da, db;
  DescribeBoth(a, b, mask_a, mask_b, path_a, path_b, colour_paths, &da, &db);
  const Correspondence c = Correspond(da, db);
  const cv::Mat canvas = DrawCorrespondence(a, b, c, !colour_paths.empty());
  WriteMarkedPng(output, canvas);
  if (json) std::cout << CorrespondenceJson(a, c).dump() << "\n";
  return 0;
}

}  // namespace cmotion
