// What an animate run found and how long each stage took
// (pipeline/animate.h).
#pragma once

#include <vector>

#include <opencv2/core.hpp>

#include "cmotion/pipeline/animate/timing.h"
#include "cmotion/pipeline/perspective.h"
#include "cmotion/pipeline/self_check.h"

namespace cmotion {

/// Seconds spent in each stage.
struct AnimateTimings {
  double contours = 0, correspondence = 0, manifold = 0, mesh = 0, frames = 0;
  /// Parts of `correspondence` and `mesh`: every reference frame's shape
  /// contexts (and its colours along the contour, read as it is described),
  /// and the chaining through them; the photo's triangulation, and the ARAP
  /// factorization.
  double describe = 0, chaining = 0, triangulation = 0, arap_factor = 0;
  /// Waiting for the background (AnimateOptions::background): all of its
  /// time on one thread, what the rest did not hide on more.
  double background = 0;
  /// The frames stage's parts, each summed over the frames (processor
  /// seconds of the threads that made them): the synthesized contour, the ARAP
  /// solve, the texture, the carving (the reference frame carried onto the
  /// frame, and the start's excess), the self-check's figures and the
  /// composite over the background; `sink`: the time the sink took (its
  /// writing), on the thread that hands the frames over.
  double synthesis = 0, arap_solve = 0, texture = 0, carve = 0, check = 0, composite = 0;
  double sink = 0;
};

struct AnimateResult {
  std::vector<cv::Mat> frames;  // CV_8UC4, the photo's size
  std::vector<cv::Mat> masks;   // CV_8UC1 0/255: the person's coverage
  int start = 0;                // the reference frame of output frame 0
  /// Eq. 16 distance of the photo's shape to each reference frame but the
  /// last (filled when the start was chosen automatically, or with
  /// AnimateOptions::pose_check), and the nearest of them.
  std::vector<double> start_distances;
  int nearest_frame = -1;
  /// The share of the photo's outline matched to a part of the reference's
  /// outline of another length than the bodies' heights give
  /// (ShapeSynthesizer::BeyondLeverLimits): 0 on every figure case of
  /// scripts/measure-animate.sh; 0.28-1 on real photos driven by another
  /// pose or view, or by a small reference whose legs merge.
  double outline_mismatch = 0;
  /// Where the sides of the carved gaps lie, pixels beyond the carried
  /// reference silhouette (< 0: inside it; AnimateOptions::carve_width_gain).
  double carve_inner_margin = 0;
  /// The reference's drift in depth as fitted (`applied` when removed).
  PerspectiveTrend perspective;
  /// The first frame in which the person leaves the picture: a tenth more
  /// of the deformed mesh's vertices past its edge (by more than 2 px) than
  /// in the photo itself; -1: never.
  int leaves_picture_at = -1;
  /// Where the photo's top-left corner is in the frames (AnimateOptions::
  /// canvas_fit; (0, 0) when the canvas is the photo's).
  cv::Point canvas_offset{0, 0};
  /// The reference's cycle (found when the output plays past its end), and
  /// whether it was played round again.
  MotionCycle cycle;
  bool looped = false;
  /// The first output frame that holds the last posture of a reference
  /// that is not cyclic; -1: none.
  int held_from = -1;
  /// The frames the run makes and their size (the photo's, or the grown
  /// canvas's): known before the first frame.
  int frame_count = 0;
  cv::Size frame_size;
  /// Per output frame, its silhouette's figures beside those of the
  /// reference frame it follows (pipeline/self_check.h: FindProblems).
  std::vector<FrameCheck> checks;
  AnimateTimings timings;
};

}  // namespace cmotion
