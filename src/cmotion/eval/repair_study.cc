#include "cmotion/eval/repair_study.h"

#include <chrono>

#include <opencv2/imgproc.hpp>

#include "cmotion/core/check.h"
#include "cmotion/eval/metrics.h"
#include "cmotion/puppet/sequence.h"
#include "cmotion/segment/silhouettes.h"

namespace cmotion {
namespace {

// Wide enough that the walk and the run stay in the picture.
const cv::Size kCanvas(720, 300);

// The adult performing `motion` at the study's other speed and phase.
puppet::RenderedSequence RenderReference(const std::string& motion,
                                         const RepairStudyOptions& options) {
  puppet::SequenceOptions ro;
  ro.motion = motion;
  ro.frames = options.reference_frames;
  ro.timing.speed = options.reference_speed;
  ro.timing.phase = options.reference_phase;
  ro.render.background = puppet::Background::kPlain;
  ro.render.size = kCanvas;
  ro.timing.travel = 0.5;
  return puppet::RenderSequence(ro, true);
}

puppet::RenderedSequence RenderClip(const std::string& motion, const std::string& body,
                                    const RepairStudyOptions& options) {
  puppet::SequenceOptions co;
  co.motion = motion;
  co.body = puppet::BodyPreset(body);
  co.frames = options.clip_frames;
  co.render.size = kCanvas;
  return puppet::RenderSequence(co, true);
}

// A gap of `length` frames cut from the middle of `clip`, with the context
// RepairGap reads and the median of the frames left as the background.
GapContext CutGap(const puppet::RenderedSequence& clip, int length,
                  const RepairStudyOptions& options) {
  CMOTION_CHECK(length + 2 * (options.repair.context + 1) <= options.clip_frames)
      << "gap of " << length << " in a clip of " << options.clip_frames;
  GapContext context;
  context.gap.first = (options.clip_frames - length) / 2;
  context.gap.last = context.gap.first + length - 1;
  std::vector<cv::Mat> good;
  for (int t = 0; t < options.clip_frames; ++t) {
    if (t < context.gap.first || t > context.gap.last) good.push_back(clip.images[t]);
  }
  context.background = MedianImage(good);
  for (int k = 0; k <= options.repair.context; ++k) {
    const int b = context.gap.first - 1 - k, a = context.gap.last + 1 + k;
    context.before.push_back({b, clip.images[b], clip.masks[b]});
    context.after.push_back({a, clip.images[a], clip.masks[a]});
  }
  return context;
}

// RepairGap by `method`, and its own-motion fallback with the clip's good
// frames either side, as RepairClip gathers them.
GapResult Repair(const GapContext& context, const RepairReference& reference,
                 const puppet::RenderedSequence& clip, RepairOptions options,
                 const std::string& method) {
  options.method = RepairMethodByName(method);
  GapResult result = RepairGap(context, reference, options);
  if (!WantsOwnMotion(&result, options)) return result;
  OwnMotion own;
  for (int t = context.gap.first - 1; t >= 0; --t) {
    own.before.push_back({t, clip.images[t], clip.masks[t]});
  }
  for (int t = context.gap.last + 1; t < static_cast<int>(clip.images.size()); ++t) {
    own.after.push_back({t, clip.images[t], clip.masks[t]});
  }
  return RepairGapWithOwnMotion(context, own, &result, options);
}

// The gap's frames of `result` scored against the clip's own.
void ScoreGap(const GapResult& result, const GapContext& context,
              const puppet::RenderedSequence& clip, const PartScoreOptions& part_scores,
              RepairStudyRow* row) {
  const int length = context.gap.last - context.gap.first + 1;
  if (!result.spans.empty()) row->cost = result.spans[0].cost;
  int textured = 0;
  for (int k = 0; k < length; ++k) {
    const int t = context.gap.first + k;
    const MaskScores s = CompareMasks(result.masks[k], clip.masks[t]);
    row->iou += s.iou / length;
    row->accuracy += s.accuracy / length;
    row->worst = std::min(row->worst, s.iou);
    if (const auto e =
            TextureError(result.frames[k], clip.images[t], result.masks[k], clip.masks[t])) {
      row->texture += *e;
      ++textured;
    }
    AddPartCounts(CountPartsDrawn(result.frames[k], result.masks[k], clip.images[t],
                                  puppet::PartGroupLabels(clip.parts[t]), puppet::kPartGroupCount,
                                  part_scores),
                  &row->parts);
  }
  if (textured > 0) row->texture /= textured;
}

}  // namespace

std::vector<RepairStudyRow> RunRepairStudy(const RepairStudyOptions& options) {
  CMOTION_CHECK(options.clip_frames >= 8) << "RepairStudyOptions.clip_frames";
  std::vector<RepairStudyRow> rows;
  const std::vector<std::string> motions =
      options.motions.empty() ? puppet::MotionNames() : options.motions;
  for (const std::string& motion : motions) {
    const puppet::RenderedSequence ref = RenderReference(motion, options);
    const RepairReference reference(ref.masks, ref.images, options.repair.points);
    for (const std::string& body : options.bodies) {
      const puppet::RenderedSequence clip = RenderClip(motion, body, options);
      for (int length : options.gaps) {
        const GapContext context = CutGap(clip, length, options);
        for (const std::string& method : options.methods) {
          const auto t0 = std::chrono::steady_clock::now();
          const GapResult result = Repair(context, reference, clip, options.repair, method);
          RepairStudyRow row;
          row.seconds =
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          row.method = method;
          row.used = result.method;
          row.motion = motion;
          row.body = body;
          row.gap = length;
          ScoreGap(result, context, clip, options.part_scores, &row);
          rows.push_back(std::move(row));
        }
      }
    }
  }
  return rows;
}

}  // namespace cmotion
