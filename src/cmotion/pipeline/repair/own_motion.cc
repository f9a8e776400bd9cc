#include "cmotion/pipeline/repair/own_motion.h"

#include <algorithm>
#include <iomanip>
#include <limits>
#include <optional>
#include <sstream>
#include <string>

#include "cmotion/core/error.h"
#include "cmotion/pipeline/repair/reference.h"
#include "cmotion/pipeline/repair/repair_gap.h"

namespace cmotion {

namespace {
double BestCost(const GapResult& r) {
  return r.spans.empty() ? std::numeric_limits<double>::infinity() : r.spans[0].cost;
}
std::string Fixed(double v) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(2) << v;
  return s.str();
}
}  // namespace

bool WantsOwnMotion(const GapResult* with_reference, const RepairOptions& options) {
  if (with_reference == nullptr) return NeedsReference(options.method);
  if (options.method != RepairMethod::kPaper) return false;
  return with_reference == nullptr || BestCost(*with_reference) > options.own_motion_from;
}

GapResult RepairGapWithOwnMotion(const GapContext& context, const OwnMotion& own,
                                 const GapResult* with_reference, const RepairOptions& options) {
  options.Check();
  std::optional<GapResult> best;
  for (const auto* run : {&own.before, &own.after}) {
    if (static_cast<int>(run->size()) < options.own_min_frames) continue;
    // The reference plays forward in time, in the order of the indices.
    std::vector<const ClipFrame*> ordered;
    for (const ClipFrame& f : *run) ordered.push_back(&f);
    std::sort(ordered.begin(), ordered.end(),
              [](const ClipFrame* a, const ClipFrame* b) { return a->index < b->index; });
    std::vector<cv::Mat> masks, images;
    for (const ClipFrame* f : ordered) masks.push_back(f->mask), images.push_back(f->image);
    GapResult r = RepairGap(
        context, RepairReference(masks, images, options.points, options.threads), options);
    r.reference_frames = {ordered.front()->index, ordered.back()->index};
    if (!best || BestCost(r) < BestCost(*best)) best = std::move(r);
  }
  if (with_reference != nullptr) {
    if (best && BestCost(*best) < BestCost(*with_reference)) {
      const std::string why =
          "the person's own frames " + std::to_string(best->reference_frames.first) + "-" +
          std::to_string(best->reference_frames.second) + " as the reference: best span cost " +
          Fixed(BestCost(*best)) + " against the reference's " + Fixed(BestCost(*with_reference));
      best->note = best->note.empty() ? why : why + "; " + best->note;
      return std::move(*best);
    }
    return *with_reference;
  }
  if (!best) {
    throw InputError("--reference", "self: gap " + std::to_string(context.gap.first) + "-" +
                                        std::to_string(context.gap.last) + " has fewer than " +
                                        std::to_string(options.own_min_frames) +
                                        " good frames in a row on either side");
  }
  return std::move(*best);
}

}  // namespace cmotion
