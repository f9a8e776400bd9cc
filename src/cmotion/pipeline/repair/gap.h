// What repair sees of the clip around one gap, and what it makes of it.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>

#include "cmotion/pipeline/repair/frame_ranges.h"

namespace cmotion {

/// A good frame of the clip: its index, colours (CV_8UC3) and the person's
/// mask (CV_8UC1 0/255).
struct ClipFrame {
  int index = 0;
  cv::Mat image;
  cv::Mat mask;
};

/// What repair sees of the clip around one gap.
struct GapContext {
  FrameSpan gap;
  /// Good frames before the gap, nearest first (before[0] is M_s); empty
  /// for a gap at the clip's start.
  std::vector<ClipFrame> before;
  /// Good frames after the gap, nearest first (after[0] is M_e); empty for
  /// a gap at the clip's end.
  std::vector<ClipFrame> after;
  /// The scene behind the person in the repaired frames (CV_8UC3, the
  /// frames' size): for a static camera, the median of the good frames.
  /// Empty: M_s's (or M_e's) frame with its person inpainted.
  cv::Mat background;
};

/// A reference span: its frames at the gap's two ends (M_s at `start`, M_e
/// at `end`; start < end), the reference frames per clip frame it plays at,
/// and its eq. 16 cost.
struct SpanChoice {
  int start = 0;
  int end = 0;
  double rate = 1;
  double cost = 0;
};

/// One gap filled: how, from which frames, the search's findings, and its
/// frames and masks.
struct GapResult {
  FrameSpan gap;
  int before = -1, after = -1;  // M_s and M_e (-1: none)
  std::string method;           // what filled the gap
  std::string note;             // why it differs from the one asked, if it does
  bool mirrored = false;        // kPaper: the reference was used mirrored
  double linear_mix = 0;        // kPaper: the weight of linear's shapes mixed in
  /// The clip's frames that served as the reference (RepairClip without a
  /// reference); -1: another clip.
  std::pair<int, int> reference_frames{-1, -1};
  std::vector<SpanChoice> spans;  // kPaper: the best spans, best first
  std::vector<int> templates;     // kXu2008, kDing2007: the reference frames used, M_s's first
  std::vector<cv::Mat> frames;    // CV_8UC3, one per gap frame
  std::vector<cv::Mat> masks;     // CV_8UC1 0/255
  double search_seconds = 0, synthesis_seconds = 0;
};

}  // namespace cmotion
