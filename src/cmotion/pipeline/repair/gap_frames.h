// The frames each gap is repaired from, gathered in passes over the clip:
// its context (the good frames nearest it on each side) and the person's
// own motion (the runs of good frames on each side up to the next missing
// one), the runs held cropped to the person.
#pragma once

#include <cstddef>
#include <vector>

#include <opencv2/core.hpp>

#include "cmotion/pipeline/repair/clip_source.h"
#include "cmotion/pipeline/repair/gap.h"
#include "cmotion/pipeline/repair/own_motion.h"

namespace cmotion::repair {

class PersonMasks;

/// The gaps' frames, gathered on demand.
class GapFrames {
 public:
  /// `gaps` of `clip` (`missing[i]`: frame i is missing), the person's
  /// `masks`; `sides`: context frames a side (M_s or M_e and
  /// RepairOptions::context more); `self_window`: a run's frames a side at
  /// most.
  GapFrames(const ClipSource& clip, const PersonMasks& masks, const std::vector<FrameSpan>& gaps,
            const std::vector<bool>& missing, int sides, int self_window);

  /// One pass over the clip gathering, for the gaps marked in `which`,
  /// their context frames (`context`) and their own motion's runs (`runs`).
  void Gather(const std::vector<bool>& which, bool context, bool runs);

  /// The gaps' contexts, nearest frames first, with `background`; moved
  /// out.
  std::vector<GapContext> TakeContexts(const cv::Mat& background);

  /// Gap g's runs, each put back on one canvas (the union of their boxes);
  /// released from here.
  OwnMotion TakeOwnMotion(std::size_t g);

 private:
  // A run's frame cropped to the person (a run is up to self_window frames a
  // side, for every gap that wants it: whole frames would take gigabytes on
  // a long clip).
  struct Crop {
    int index;
    cv::Rect box;
    cv::Mat image, mask;
  };
  // Which gaps want a frame, on which side, for what.
  struct Wanted {
    std::size_t gap;
    bool before, context, run;
  };
  static Crop CropOf(const ClipFrame& f);
  static std::vector<ClipFrame> Assemble(std::vector<Crop>* crops);

  const ClipSource& clip_;
  const PersonMasks& masks_;
  std::vector<FrameSpan> gaps_;
  std::vector<bool> missing_;
  int sides_, self_window_;
  std::vector<GapContext> contexts_;
  std::vector<std::vector<Crop>> own_before_, own_after_;
};

}  // namespace cmotion::repair
