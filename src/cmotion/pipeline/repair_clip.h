// repair on a whole clip: a frame folder or a video file read in passes (so
// that a long clip is never held in memory), the person's masks from a
// folder, from the clip's own mask_NNNN.png or extracted against the
// clip's median background, the missing frames given or found, every gap
// filled (pipeline/repair.h), and every frame handed to a sink in order.
//
// Its stages, under pipeline/repair/:
//   clip_source.h    ClipSource, ClipMedian: the clip read in passes
//   clip_options.h   ClipRepairOptions
//   person_masks.h   the person chosen and their masks
//   find_missing.h   gap finding (--missing auto, or the frames given)
//   gap_frames.h     each gap's context and own-motion runs gathered
//   clip_gaps.h      every gap repaired (repair_gap.h, own_motion.h)
//   damaged_frame.h  a damaged frame replaced around the person only
//   clip_writer.h    every frame to the sink, in order
//   report.h         RepairReport and its JSON (run.json)
#pragma once

#include <functional>

#include <opencv2/core.hpp>

#include "cmotion/pipeline/repair.h"
#include "cmotion/pipeline/repair/clip_options.h"
#include "cmotion/pipeline/repair/clip_source.h"
#include "cmotion/pipeline/repair/report.h"

namespace cmotion {

/// Repairs `clip` with `reference` (null: the person's own motion either
/// side of each gap, ClipRepairOptions::self_window; or, for a method that
/// needs no reference, the gaps' context alone) and calls `sink(index,
/// frame, mask, repaired)` for every index 0..frames-1 in order: good frames
/// as they are with their masks, repaired ones filled. Nothing is handed to
/// the sink before every gap is repaired, so bad input throws first.
/// `progress` (may be empty): (done, total) over the frames written.
/// Returns the report, all but its `reference`, `reference_source` and
/// `seconds`, which are the caller's to set.
RepairReport RepairClip(const ClipSource& clip, const RepairReference* reference,
                        const ClipRepairOptions& options,
                        const std::function<void(int, const cv::Mat&, const cv::Mat&, bool)>& sink,
                        const std::function<void(int, int)>& progress = {});

}  // namespace cmotion
