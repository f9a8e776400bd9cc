// The paper's Table I on the figure generator's inputs: per-frame times of
// the contour manifold's construction (CMC) with OLPP, Isomap and LLE, and
// of the object motion synthesis (OMS), at the paper's five object sizes;
// and animate end to end at one and several threads.
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "cmotion/pipeline/animate.h"

namespace cmotion {

struct SpeedTableOptions {
  int repetitions = 5;  // each time the median of this many runs
  int frames = 20;      // reference frames m
  int points = 200;     // contour points n of the OLPP column (animate's)
  /// n of the three-method columns: Isomap's geodesics and LLE's
  /// eigenproblem are dense in the m n nodes.
  int shared_points = 50;
  std::vector<cv::Size> sizes = {{549, 554}, {552, 376}, {300, 387}, {556, 818}, {500, 333}};
  void Check() const;
};

/// Milliseconds per frame, medians.
struct SpeedRow {
  cv::Size size;
  int stature = 0;                   // the figure's height in pixels
  double cmc_olpp = 0;               // contours, chained correspondence, OLPP manifold; n = points
  double cmc_shared[3] = {0, 0, 0};  // OLPP, Isomap, LLE on the same trajectories, n = shared
  double oms = 0;                    // ARAP solve and texture (2 x 2 supersampling)
  double oms_plain = 0;              // the same, one sample per pixel
  int vertices = 0;                  // of the photo's mesh
};

/// One row per size. The reference is the adult figure walking (travel 0.3),
/// the photo the stocky figure's first frame, both at that size.
std::vector<SpeedRow> MeasureTableOne(const SpeedTableOptions& options);

/// The paper's Table I (seconds per frame): Isomap, LLE, ours (CMC) and OMS.
struct PaperRow {
  cv::Size size;
  double isomap, lle, cmc, oms;
};
const std::vector<PaperRow>& PaperTableOne();

/// Animate end to end (the walk on the spot, a `frames`-frame reference
/// in memory), its frames handed to a sink that keeps nothing (`output`
/// "none") or written by FrameOutput to a fresh temporary folder ("folder":
/// PNGs) or video ("mp4"): the median over `repetitions` runs of the whole
/// call and the writing, and that run's stage times.
struct EndToEndRun {
  int threads = 1;
  int frames = 0;
  double seconds = 0;
  AnimateTimings timings;
};
EndToEndRun MeasureAnimateEndToEnd(cv::Size size, int frames, int threads, int repetitions,
                                   const std::string& output = "none");

/// Repair end to end: a `frames`-frame clip of the stocky figure walking
/// (a folder of frames and masks at `size`) with an 8-frame gap every 40
/// frames, repaired by the paper's method with the adult's walk (its first 60 frames at most) as
/// the reference, the frames handed to a sink that keeps nothing or written as for
/// MeasureAnimateEndToEnd. `frames` (of EndToEndRun): the clip's.
EndToEndRun MeasureRepairEndToEnd(cv::Size size, int frames, int threads, int repetitions,
                                  const std::string& output = "none");

/// Per-frame costs (ms, medians, one core) as one input grows, the others
/// as in Table I's 556 x 818 row: `what` = "points" (contour points n:
/// 100-800), "frames" (reference frames m: 25-400, the walk on the spot) or
/// "size" (the photo and reference at 50-200 % of 556 x 818).
struct ScalingRow {
  int value = 0;  // n, m, or the size in percent
  double cmc = 0, oms = 0;
};
std::vector<ScalingRow> MeasureScaling(const std::string& what, int repetitions);

}  // namespace cmotion
