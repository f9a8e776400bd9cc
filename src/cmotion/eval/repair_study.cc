#include "cmotion/eval/repair_study.h"

#include <chrono>

#include <opencv2/imgproc.hpp>

#include "cmotion/core/check.h"
#include "cmotion/eval/metrics.h"
#include "cmotion/puppet/sequence.h"
#include "cmotion/segment/silhouettes.h"

namespace cmotion {
namespace {}  // namespace

std::vector<RepairStudyRow> RunRepairStudy(const RepairStudyOptions& options) {
  CMOTION_CHECK(options.clip_frames >= 8) << "RepairStudyOptions.clip_frames";
  std::vector<RepairStudyRow> rows;
  const std::vector<std::string> motions =
      options.motions.empty() ? puppet::MotionNames() : options.motions;
  for (const std::string& motion : motions) {
    puppet::SequenceOptions ro;
    ro.motion = motion;
    ro.frames = options.reference_frames;
    ro.timing.speed = options.reference_speed;
    ro.timing.phase = options.reference_phase;
    ro.render.background = puppet::Background::kPlain;
    // Wide enough that the walk and the run stay in the picture.
    ro.render.size = cv::Size(720, 300);
    ro.timing.travel = 0.5;
    const puppet::RenderedSequence ref = puppet::RenderSequence(ro, true);
    const RepairReference reference(ref.masks, ref.images, options.repair.points);
    for (const std::string& body : options.bodies) {
      puppet::SequenceOptions co;
      co.motion = motion;
      co.body = puppet::BodyPreset(body);
      co.frames = options.clip_frames;
      co.render.size = cv::Size(720, 300);  // the run stays in the picture
      const puppet::RenderedSequence clip = puppet::RenderSequence(co, true);
      for (int length : options.gaps) {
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
        for (const std::string& method : options.methods) {
          RepairOptions ro_repair = options.repair;
          ro_repair.method = RepairMethodByName(method);
          const auto t0 = std::chrono::steady_clock::now();
          GapResult result = RepairGap(context, reference, ro_repair);
          if (WantsOwnMotion(&result, ro_repair)) {
            // The clip's good frames either side, as RepairClip gathers them.
            OwnMotion own;
            for (int t = context.gap.first - 1; t >= 0; --t) {
              own.before.push_back({t, clip.images[t], clip.masks[t]});
            }
            for (int t = context.gap.last + 1; t < options.clip_frames; ++t) {
              own.after.push_back({t, clip.images[t], clip.masks[t]});
            }
            result = RepairGapWithOwnMotion(context, own, &result, ro_repair);
          }
          RepairStudyRow row;
          row.seconds =
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          row.method = method;
          row.used = result.method;
          row.motion = motion;
          row.body = body;
          row.gap = length;
          if (!result.spans.empty()) row.cost = result.spans[0].cost;
          int textured = 0;
          for (int k = 0; k < length; ++k) {
            const int t = context.gap.first + k;
            const MaskScores s = CompareMasks(result.masks[k], clip.masks[t]);
            row.iou += s.iou / length;
            row.accuracy += s.accuracy / length;
            row.worst = std::min(row.worst, s.iou);
            if (const auto e = TextureError(result.frames[k], clip.images[t], result.masks[k],
                                            clip.masks[t])) {
              row.texture += *e;
              ++textured;
            }
          }
          if (textured > 0) row.texture /= textured;
          rows.push_back(row);
        }
      }
    }
  }
  return rows;
}

}  // namespace cmotion
