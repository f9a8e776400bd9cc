// Every frame of a repaired clip to the sink, in order: the good ones as
// they are with their masks, the repaired ones filled (a damaged one kept
// around the person, damaged_frame.h).
#pragma once

#include <functional>
#include <vector>

#include <opencv2/core.hpp>

#include "cmotion/pipeline/repair/clip_options.h"
#include "cmotion/pipeline/repair/clip_source.h"
#include "cmotion/pipeline/repair/gap.h"

namespace cmotion::repair {

class PersonMasks;

/// `sink(index, frame, mask, repaired)`; `progress(done, total)`.
using FrameSink = std::function<void(int, const cv::Mat&, const cv::Mat&, bool)>;
using ProgressSink = std::function<void(int, int)>;

/// One pass over `clip` handing every index 0..frames-1 to `sink` in order.
/// `gaps`: the repaired gaps in order, their frames and masks released as
/// they are written; `missing[i]`: frame i is in a gap; `besides[g]`: gap
/// g's BesidesThePerson (empty: the gap's frames are written whole).
/// `progress` may be empty.
void WriteClip(const ClipSource& clip, const PersonMasks& masks, const std::vector<bool>& missing,
               const ClipRepairOptions& options, const cv::Mat& background,
               const std::vector<cv::Mat>& besides, std::vector<GapResult>* gaps,
               const FrameSink& sink, const ProgressSink& progress);

}  // namespace cmotion::repair
