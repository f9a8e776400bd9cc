#include "cmotion/pipeline/self_check.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include <opencv2/imgproc.hpp>

namespace cmotion {

int CountPieces(const cv::Mat& binary, int connectivity, int least, bool skip_touching_edge) {
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(binary, labels, stats, centroids, connectivity);
  int count = 0;
  for (int i = 1; i < n; ++i) {
    if (stats.at<int>(i, cv::CC_STAT_AREA) < least) continue;
    const int x = stats.at<int>(i, cv::CC_STAT_LEFT), y = stats.at<int>(i, cv::CC_STAT_TOP);
    const int w = stats.at<int>(i, cv::CC_STAT_WIDTH), h = stats.at<int>(i, cv::CC_STAT_HEIGHT);
    if (skip_touching_edge && (x == 0 || y == 0 || x + w == binary.cols || y + h == binary.rows))
      continue;
    ++count;
  }
  return count;
}

SilhouetteFigures MeasureSilhouette(const cv::Mat& mask) {
  CV_Assert(mask.type() == CV_8UC1);
  SilhouetteFigures f;
  const cv::Rect box = cv::boundingRect(mask);
  if (box.area() == 0) return f;
  f.top = box.y;
  f.bottom = box.y + box.height - 1;
  f.at_border =
      box.x == 0 || box.y == 0 || box.x + box.width == mask.cols || box.y + box.height == mask.rows;
  // Everything else inside the person's box with a pixel of margin: the
  // background's pieces there that do not reach the margin are holes.
  const cv::Rect padded = cv::Rect(box.x - 1, box.y - 1, box.width + 2, box.height + 2) &
                          cv::Rect(0, 0, mask.cols, mask.rows);
  const cv::Mat on = mask(padded) != 0;
  f.area = cv::countNonZero(on);
  f.components = CountPieces(on, 8, LeastPiece(f.area), false);
  const cv::Mat background = on == 0;
  f.holes = CountPieces(background, 4, std::max(12, f.area / 500), true);
  return f;
}

std::vector<SelfCheckFinding> FindProblems(const std::vector<FrameCheck>& frames,
                                           const SelfCheckLimits& limits) {
  std::vector<SelfCheckFinding> found;
  if (frames.empty()) return found;
  const SilhouetteFigures& first = frames[0].ours;
  const SilhouetteFigures& first_ref = frames[0].reference;
  const auto change = [](int before, int after) {
    return before > 0 ? std::abs(after - before) / static_cast<double>(before) : 0.0;
  };
  for (std::size_t k = 1; k < frames.size(); ++k) {
    const int frame = static_cast<int>(k);
    const SilhouetteFigures& ours = frames[k].ours;
    const SilhouetteFigures& ref = frames[k].reference;
    const double ours_change = change(frames[k - 1].ours.area, ours.area);
    const double ref_change = change(frames[k - 1].reference.area, ref.area);
    if (ours_change > limits.area_change && ours_change > ref_change + limits.area_slack)
      found.push_back({frame, "area", ours_change, ref_change});
    if (ours.components > std::max({1, ref.components, first.components}))
      found.push_back({frame, "components", static_cast<double>(ours.components),
                       static_cast<double>(ref.components)});
    if (ours.holes > ref.holes)
      found.push_back(
          {frame, "holes", static_cast<double>(ours.holes), static_cast<double>(ref.holes)});
    if (ours.area > 0 && first.Height() > 0 && first_ref.Height() > 0 && ref.area > 0) {
      const double ours_off = (ours.bottom - first.bottom) / static_cast<double>(first.Height());
      const double ref_off =
          (ref.bottom - first_ref.bottom) / static_cast<double>(first_ref.Height());
      if (std::abs(ref_off) <= limits.ground && std::abs(ours_off) > limits.ground)
        found.push_back({frame, "ground", ours_off, ref_off});
    }
    if (ours.at_border && !first.at_border)
      found.push_back({frame, "border", 1.0, ref.at_border ? 1.0 : 0.0});
  }
  return found;
}

std::string SummarizeProblems(const std::vector<SelfCheckFinding>& findings, int frames) {
  static const std::map<std::string, std::string> kNames = {{"area", "area jumps"},
                                                            {"components", "falls apart"},
                                                            {"holes", "holes"},
                                                            {"ground", "feet off the ground"},
                                                            {"border", "at the edge"}};
  std::map<std::string, std::vector<int>> at;
  std::vector<int> flagged;
  for (const SelfCheckFinding& f : findings) {
    at[f.what].push_back(f.frame);
    flagged.push_back(f.frame);
  }
  std::sort(flagged.begin(), flagged.end());
  flagged.erase(std::unique(flagged.begin(), flagged.end()), flagged.end());
  std::ostringstream out;
  out << flagged.size() << " of " << frames << " frames flagged (";
  bool first_kind = true;
  for (const auto& [what, list] : at) {
    out << (first_kind ? "" : "; ") << kNames.at(what) << " at ";
    first_kind = false;
    // Runs of consecutive frames as ranges, the first four runs.
    int runs = 0;
    for (std::size_t i = 0; i < list.size(); ++runs) {
      std::size_t j = i;
      while (j + 1 < list.size() && list[j + 1] == list[j] + 1) ++j;
      if (runs == 4) {
        out << ", ...";
        break;
      }
      out << (runs ? ", " : "") << list[i];
      if (j > i) out << "-" << list[j];
      i = j + 1;
    }
  }
  out << ")";
  return out.str();
}

}  // namespace cmotion
