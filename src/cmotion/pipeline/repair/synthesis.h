// The paper's synthesis across a gap, both ways: the person of M_s driven
// forward by the chosen reference span, the person of M_e driven backward
// by it, each carried onto the other end, the two blended along the gap.
#pragma once

#include <vector>

#include <opencv2/core.hpp>

#include "cmotion/pipeline/repair/gap.h"
#include "cmotion/pipeline/repair/options.h"
#include "cmotion/pipeline/repair/reference.h"

namespace cmotion::repair {

/// The person of `from` moved by the reference frames `first`..`last` (in
/// that order; last < first plays it backwards) at `times` after `first`
/// (Animate, transparent): one RGBA layer per time, the first the person as
/// in its frame.
std::vector<cv::Mat> SynthesizedLayers(const ClipFrame& from, const RepairReference& reference,
                                       bool mirrored, int first, int last,
                                       const std::vector<double>& times,
                                       const RepairOptions& options);

/// The gap's RGBA layers (one per gap frame) synthesized with `span` of the
/// reference (`mirrored` or not): forward from M_s, backward from M_e (with
/// RepairOptions::blend, or when M_s is missing), blended across the gap
/// (BlendAcrossGap) when both are made.
std::vector<cv::Mat> SynthesizeAcrossGap(const GapContext& context,
                                         const RepairReference& reference, bool mirrored,
                                         const SpanChoice& span, const RepairOptions& options);

}  // namespace cmotion::repair
