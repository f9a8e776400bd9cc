#include "cmotion/pipeline/repair/find_missing.h"

#include <algorithm>

#include <Eigen/Core>
#include <opencv2/imgproc.hpp>

#include "cmotion/contour/contour.h"
#include "cmotion/core/error.h"
#include "cmotion/core/median.h"
#include "cmotion/match/correspondence.h"
#include "cmotion/match/shape_distance.h"
#include "cmotion/pipeline/repair/person_masks.h"

namespace cmotion::repair {
namespace {

// What one pass over the clip measures of each frame: why it is missing
// (empty: not so far), the person's area, centroid and height, and the eq.
// 16 distance to the previous measured frame (`prev_of`; -1: none).
struct FrameMeasures {
  std::vector<std::string> reason;
  std::vector<double> area, d_prev, height;
  std::vector<cv::Point2d> centre;
  std::vector<int> prev_of;
  std::vector<bool> outside;  // before or after a tracked person
  explicit FrameMeasures(int n)
      : reason(n),
        area(n, 0),
        d_prev(n, -1),
        height(n, 0),
        centre(n),
        prev_of(n, -1),
        outside(n, false) {}
};

FrameMeasures MeasureFrames(const ClipSource& clip, const PersonMasks& masks,
                            const ClipRepairOptions& o) {
  FrameMeasures f(clip.frames());
  for (int i = 0; i < clip.frames(); ++i) {
    if (!clip.present(i)) f.reason[i] = "absent";
  }
  ContourOptions co;
  co.points = o.repair.points;
  Eigen::MatrixXd last_histograms;
  int last = -1;
  clip.ForEach([&](int i, const cv::Mat& image) {
    if (IsBlank(image, o)) {
      f.reason[i] = "blank";
      return true;
    }
    if (!masks.has(i)) {
      f.reason[i] = "no mask";
      return true;
    }
    if (!masks.covers(i)) {
      f.outside[i] = true;
      return true;
    }
    const cv::Mat mask = masks.Of(i, image);
    f.area[i] = cv::countNonZero(mask);
    if (f.area[i] > 0) {
      const cv::Moments mo = cv::moments(mask, true);
      f.centre[i] = {mo.m10 / mo.m00, mo.m01 / mo.m00};
      f.height[i] = cv::boundingRect(mask).height;
    }
    if (f.area[i] < 30) {
      f.reason[i] = "no person";
      return true;
    }
    const Eigen::MatrixXd h =
        Describe(ExtractContour(mask, co, "frame " + std::to_string(i))).histograms;
    if (last >= 0) {
      f.d_prev[i] = ShapeDistanceFromHistograms(last_histograms, h);
      f.prev_of[i] = last;
    }
    last_histograms = h;
    last = i;
    return true;
  });
  return f;
}

// Areas against the clip's median and the neighbours' (`seen`: the frames
// measured, in order).
void MarkAreaOutliers(const std::vector<int>& seen, const ClipRepairOptions& o, FrameMeasures* f) {
  std::vector<double> areas;
  for (int i : seen) areas.push_back(f->area[i]);
  const double clip_area = Median(areas);
  for (std::size_t k = 0; k < seen.size(); ++k) {
    const int i = seen[k];
    if (f->area[i] < o.min_area_fraction * clip_area) {
      f->reason[i] = "no person";
      continue;
    }
    std::vector<double> around;
    for (int j = static_cast<int>(k) - 3; j <= static_cast<int>(k) + 3; ++j) {
      if (j >= 0 && j < static_cast<int>(seen.size()) && j != static_cast<int>(k))
        around.push_back(f->area[seen[j]]);
    }
    const double local = Median(around);
    if (local > 0 && (f->area[i] > o.area_jump * local || f->area[i] * o.area_jump < local)) {
      f->reason[i] = "area jump";
    }
  }
}

// A person far from where the neighbours either side put them (a frame
// spliced in from elsewhere).
void MarkPositionJumps(const std::vector<int>& seen, const ClipRepairOptions& o, FrameMeasures* f) {
  std::vector<double> heights;
  for (int i : seen) heights.push_back(f->height[i]);
  const double clip_height = Median(heights);
  const std::vector<std::string>& reason = f->reason;
  for (std::size_t k = 1; k + 1 < seen.size(); ++k) {
    const int a = seen[k - 1], i = seen[k], b = seen[k + 1];
    if (!reason[i].empty() || !reason[a].empty() || !reason[b].empty()) continue;
    const double w = static_cast<double>(i - a) / (b - a);
    const cv::Point2d expected = (1 - w) * f->centre[a] + w * f->centre[b];
    const double jump = cv::norm(f->centre[i] - expected);
    if (jump > o.position_jump * clip_height && jump > 2 * cv::norm(f->centre[b] - f->centre[a])) {
      f->reason[i] = "position jump";
    }
  }
}

// A shape unlike both its neighbours (`distances`: the clip's distances
// between neighbours).
void MarkShapeOutliers(const std::vector<int>& seen, const std::vector<double>& distances,
                       const ClipRepairOptions& o, FrameMeasures* f) {
  const double limit = std::max(0.15, o.shape_factor * Median(distances));
  for (std::size_t k = 0; k + 1 < seen.size(); ++k) {
    const int i = seen[k], next = seen[k + 1];
    if (!f->reason[i].empty() || f->d_prev[i] < 0 || f->prev_of[next] != i) continue;
    if (f->d_prev[i] > limit && f->d_prev[next] > limit) f->reason[i] = "shape outlier";
  }
}

}  // namespace

bool IsBlank(const cv::Mat& image, const ClipRepairOptions& o) {
  cv::Scalar mean, spread;
  cv::meanStdDev(image, mean, spread);
  const double m = (mean[0] + mean[1] + mean[2]) / 3;
  const double s = std::max({spread[0], spread[1], spread[2]});
  return (m < o.blank_level && s < o.blank_spread) || s < 2;
}

std::vector<MissingFrame> FindMissing(const ClipSource& clip, const PersonMasks& masks,
                                      const ClipRepairOptions& o) {
  const int n = clip.frames();
  FrameMeasures f = MeasureFrames(clip, masks, o);
  std::vector<int> seen;
  std::vector<double> distances;
  for (int i = 0; i < n; ++i) {
    if (f.reason[i].empty() && !f.outside[i]) {
      seen.push_back(i);
      if (f.d_prev[i] >= 0) distances.push_back(f.d_prev[i]);
    }
  }
  MarkAreaOutliers(seen, o, &f);
  MarkPositionJumps(seen, o, &f);
  MarkShapeOutliers(seen, distances, o, &f);
  std::vector<MissingFrame> found;
  for (int i = 0; i < n; ++i) {
    if (!f.reason[i].empty()) found.push_back({i, f.reason[i]});
  }
  return found;
}

std::vector<MissingFrame> GivenMissing(const std::vector<FrameSpan>& named, const ClipSource& clip,
                                       const PersonMasks& masks, const RepairReport& report) {
  const int n = clip.frames();
  std::vector<bool> given(n, false);
  for (const FrameSpan& s : named) {
    for (int i = s.first; i <= s.last; ++i) given[i] = true;
    // A tracked person must be in the frames beside the gap.
    for (const int side : {s.first - 1, s.last + 1}) {
      if (side >= 0 && side < n && !masks.covers(side)) {
        throw InputError("--missing",
                         "frames " + std::to_string(s.first) + "-" + std::to_string(s.last) +
                             ": the person (track " + std::to_string(report.person_track) +
                             ", frames " + std::to_string(report.person_first) + "-" +
                             std::to_string(report.person_last) + ") is not in frame " +
                             std::to_string(side) + " beside them");
      }
    }
  }
  std::vector<MissingFrame> missing;
  for (int i = 0; i < n; ++i) {
    if (given[i])
      missing.push_back({i, "given"});
    else if (!clip.present(i))
      missing.push_back({i, "absent"});
  }
  return missing;
}

std::vector<FrameSpan> GapsOf(const std::vector<bool>& missing) {
  std::vector<FrameSpan> gaps;
  for (int i = 0; i < static_cast<int>(missing.size()); ++i) {
    if (!missing[i]) continue;
    if (!gaps.empty() && gaps.back().last == i - 1)
      gaps.back().last = i;
    else
      gaps.push_back({i, i});
  }
  return gaps;
}

}  // namespace cmotion::repair
