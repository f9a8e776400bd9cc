// repair (the paper's motion repairing, §III experiment 2, eq. 16): the
// missing frames of a person in a clip, given the good frames either side of
// each gap and a reference motion performed by someone else. The reference
// span whose postures best match the frames around the gap (eq. 16, with
// context frames on each side) is resampled to the gap's length and drives
// the synthesis of the person of the frame before the gap (and, blended
// along the gap, of the frame after it), rendered with that frame's texture.
//
// One gap's repair, as its stages under pipeline/repair/:
//   method.h        the methods (the paper's and the baselines)
//   frame_ranges.h  "A-B[,C-D...]" (--missing)
//   gap.h           ClipFrame, GapContext, SpanChoice, GapResult
//   options.h       RepairOptions
//   reference.h     RepairReference: the reference described once
//   span_search.h   eq. 16 with context (FindSpans, SearchSpans)
//   synthesis.h     synthesis forward and backward; blend.h the blend
//   paper.h         the paper's method: search, fallbacks, synthesis, mix
//   linear.h        the linear baseline and fallback; hold.h, flow.h,
//                   templates.h (xu2008.h, ding2007.h) the other baselines
//   own_motion.h    the person's own motion as the reference
//   repair_gap.h    RepairGap: one gap by the method asked
#pragma once

#include "cmotion/pipeline/repair/blend.h"
#include "cmotion/pipeline/repair/frame_ranges.h"
#include "cmotion/pipeline/repair/gap.h"
#include "cmotion/pipeline/repair/method.h"
#include "cmotion/pipeline/repair/options.h"
#include "cmotion/pipeline/repair/own_motion.h"
#include "cmotion/pipeline/repair/reference.h"
#include "cmotion/pipeline/repair/repair_gap.h"
#include "cmotion/pipeline/repair/span_search.h"
