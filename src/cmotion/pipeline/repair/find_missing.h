// Gap finding: the frames to repair, given (--missing A-B,...) or found
// (--missing auto: absent, blank, no person, or a silhouette abnormal
// against its neighbours), joined into gaps.
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "cmotion/pipeline/repair/clip_options.h"
#include "cmotion/pipeline/repair/clip_source.h"
#include "cmotion/pipeline/repair/frame_ranges.h"
#include "cmotion/pipeline/repair/report.h"

namespace cmotion::repair {

class PersonMasks;

/// Whether a frame is blank: the mean of its channels under
/// ClipRepairOptions::blank_level and their spread under blank_spread, or
/// one flat colour (spread under 2).
bool IsBlank(const cv::Mat& image, const ClipRepairOptions& o);

/// The frames found missing by `auto` (one pass over the clip), in order.
std::vector<MissingFrame> FindMissing(const ClipSource& clip, const PersonMasks& masks,
                                      const ClipRepairOptions& o);

/// The frames named (`named`, ParseMissing's), and any absent from the
/// clip, in order. Throws InputError("--missing") when a tracked person
/// (`masks`, the track in `report`) is not in a frame beside a range.
std::vector<MissingFrame> GivenMissing(const std::vector<FrameSpan>& named, const ClipSource& clip,
                                       const PersonMasks& masks, const RepairReport& report);

/// The runs of consecutive missing frames (`missing[i]`), in order.
std::vector<FrameSpan> GapsOf(const std::vector<bool>& missing);

}  // namespace cmotion::repair
