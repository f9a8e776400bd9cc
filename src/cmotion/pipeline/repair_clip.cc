#include "cmotion/pipeline/repair_clip.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "cmotion/core/error.h"
#include "cmotion/pipeline/repair/clip_gaps.h"
#include "cmotion/pipeline/repair/clip_writer.h"
#include "cmotion/pipeline/repair/damaged_frame.h"
#include "cmotion/pipeline/repair/find_missing.h"
#include "cmotion/pipeline/repair/gap_frames.h"
#include "cmotion/pipeline/repair/person_masks.h"

namespace cmotion {
namespace {

// The frames named (--missing A-B,...; none for auto), the frame a
// --person seed is in (-1 given: the frame before the first gap named, or
// the clip's first) and the longest gap named (the tracker bridges it).
struct NamedFrames {
  std::vector<FrameSpan> spans;
  int person_frame = -1, longest_gap = 0;
};

NamedFrames NamedFramesOf(const ClipRepairOptions& options, int frames) {
  NamedFrames named;
  if (options.missing != "auto") named.spans = ParseMissing(options.missing, frames);
  for (const FrameSpan& s : named.spans)
    named.longest_gap = std::max(named.longest_gap, s.length());
  named.person_frame = options.person_frame;
  if (named.person_frame < 0) {
    named.person_frame = named.spans.empty() ? 0 : std::max(0, named.spans.front().first - 1);
  }
  return named;
}

// The report's inputs, as asked.
RepairReport StartReport(const ClipSource& clip, const ClipRepairOptions& options) {
  RepairReport report;
  report.video = clip.path().string();
  report.masks = options.masks.string();
  report.missing_asked = options.missing;
  report.repair = options.repair;
  report.frames = clip.frames();
  return report;
}

// The missing frames marked, and every frame missing refused.
std::vector<bool> MissingMarks(const std::vector<MissingFrame>& found, int frames) {
  std::vector<bool> missing(frames, false);
  for (const MissingFrame& f : found) missing[f.index] = true;
  if (static_cast<int>(found.size()) == frames) {
    throw InputError("--missing",
                     "every frame of the clip would be missing: nothing to repair from");
  }
  return missing;
}

// The paper's method needs a reference long enough for every gap at the
// slowest rate.
void CheckReferenceLength(const std::vector<FrameSpan>& gaps, const RepairReference* reference,
                          const RepairOptions& options) {
  if (options.method != RepairMethod::kPaper || reference == nullptr) return;
  for (const FrameSpan& g : gaps) {
    const int need = static_cast<int>(std::ceil(options.min_rate * (g.length() + 1))) + 1;
    if (reference->frames() < need) {
      throw InputError("--reference", "has " + std::to_string(reference->frames()) +
                                          " frames, too few for the gap " +
                                          std::to_string(g.first) + "-" + std::to_string(g.last) +
                                          " (at least " + std::to_string(need) + ")");
    }
  }
}

// Only a gap with a frame present (damaged, not absent) keeps its own
// picture around the person: its BesidesThePerson (empty for the others).
std::vector<cv::Mat> BesidesOfDamaged(const ClipSource& clip,
                                      const std::vector<GapContext>& contexts,
                                      const ClipRepairOptions& options, const cv::Mat& background) {
  std::vector<cv::Mat> besides(contexts.size());
  if (!options.keep_damaged_background) return besides;
  for (std::size_t g = 0; g < contexts.size(); ++g) {
    bool present = false;
    const FrameSpan& gap = contexts[g].gap;
    for (int i = gap.first; i <= gap.last && !present; ++i) present = clip.present(i);
    if (present) besides[g] = repair::BesidesThePerson(contexts[g], background);
  }
  return besides;
}

}  // namespace

RepairReport RepairClip(const ClipSource& clip, const RepairReference* reference,
                        const ClipRepairOptions& options,
                        const std::function<void(int, const cv::Mat&, const cv::Mat&, bool)>& sink,
                        const std::function<void(int, int)>& progress) {
  options.Check();
  RepairReport report = StartReport(clip, options);
  const cv::Mat background = ClipMedian(clip, options.background_samples);
  // The person chosen, and the frames missing: given (and any absent), or found.
  const NamedFrames named = NamedFramesOf(options, clip.frames());
  const repair::PersonMasks masks(clip, options.masks, background, options, named.person_frame,
                                  named.longest_gap, &report);
  report.masks_from = masks.from();
  report.missing = options.missing == "auto"
                       ? repair::FindMissing(clip, masks, options)
                       : repair::GivenMissing(named.spans, clip, masks, report);
  const std::vector<bool> missing = MissingMarks(report.missing, clip.frames());
  const std::vector<FrameSpan> gaps = repair::GapsOf(missing);
  CheckReferenceLength(gaps, reference, options.repair);
  // Each gap's context (and, without a reference, its own motion's runs).
  repair::GapFrames frames(clip, masks, gaps, missing, options.repair.context + 1,
                           options.self_window);
  const bool runs_now = reference == nullptr && !repair::ReferenceFree(reference, options.repair);
  frames.Gather(std::vector<bool>(gaps.size(), true), true, runs_now);
  std::vector<GapContext> contexts = frames.TakeContexts(background);
  // Each frame's largest region is the person: say where another is as
  // large as a person could be beside it.
  if (masks.from() == "extracted") {
    report.several_people_at = repair::SeveralPeopleAt(contexts, background);
  }
  report.gaps = repair::RepairClipGaps(contexts, reference, options.repair, &frames);
  const std::vector<cv::Mat> besides = BesidesOfDamaged(clip, contexts, options, background);
  contexts.clear();
  repair::WriteClip(clip, masks, missing, options, background, besides, &report.gaps, sink,
                    progress);
  return report;
}

}  // namespace cmotion
