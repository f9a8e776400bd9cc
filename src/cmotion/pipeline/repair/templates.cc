#include "cmotion/pipeline/repair/templates.h"

#include <vector>

#include <opencv2/core.hpp>

#include "cmotion/pipeline/animate.h"
#include "cmotion/pipeline/repair/composite.h"
#include "cmotion/pipeline/repair/ding2007.h"
#include "cmotion/pipeline/repair/end_distances.h"
#include "cmotion/pipeline/repair/layers.h"
#include "cmotion/pipeline/repair/linear.h"
#include "cmotion/pipeline/repair/xu2008.h"

namespace cmotion::repair {
namespace {

// The person of `from` driven by the reference frames `indices` in that
// order (the first: the pose `from` is taken to be in), one RGBA layer per
// later index, each moved so that its centroid runs evenly from M_s's to
// M_e's: templates picked from anywhere in the reference have no root
// travel of their own to follow.
std::vector<cv::Mat> TemplateLayers(const GapContext& context, const RepairReference& reference,
                                    bool mirrored, const std::vector<int>& indices,
                                    const RepairOptions& options) {
  std::vector<cv::Mat> masks, images;
  for (int t : indices) {
    cv::Mat m = reference.masks()[t], im;
    if (!reference.images().empty()) im = reference.images()[t];
    if (mirrored) {
      cv::flip(m, m, 1);
      if (!im.empty()) cv::flip(im, im, 1);
    }
    masks.push_back(m);
    if (!im.empty()) images.push_back(im);
  }
  AnimateOptions a = options.animate;
  a.points = options.points;
  a.start = 0;
  a.times.clear();
  a.background = BackgroundMode::kTransparent;
  a.loop = false;
  a.pose_check = false;
  const ClipFrame& s = context.before[0];
  const std::vector<cv::Mat> frames = Animate(s.image, s.mask, masks, images, a).frames;
  const cv::Point2d cs = Centroid(s.mask), ce = Centroid(context.after[0].mask);
  const int count = static_cast<int>(indices.size()) - 1;
  std::vector<cv::Mat> layers;
  for (int k = 1; k <= count; ++k) {
    const cv::Point2d want = cs + (ce - cs) * (k / (count + 1.0));
    layers.push_back(Shifted(frames[k], want - Centroid(Alpha(frames[k]) > 127)));
  }
  return layers;
}

}  // namespace

void FillByTemplates(const GapContext& context, const RepairReference& reference,
                     const RepairOptions& options, GapResult* result) {
  if (context.before.empty() || context.after.empty()) {
    result->note = result->method + " needs good frames on both sides of the gap";
    FillByLinearOrHold(context, options.points, result);
    return;
  }
  auto t0 = Clock::now();
  const EndDistances ends = DistancesOfEnds(context, reference, options);
  result->mirrored = ends.mirrored;
  const int count = context.gap.length();
  const std::vector<int> seq =
      options.method == RepairMethod::kXu2008
          ? XuSequence(reference, ends.mirrored, ends.near, ends.far, count, options.threads)
          : DingSequence(context, reference, ends.mirrored, count);
  result->templates = seq;
  result->search_seconds = Since(t0);
  t0 = Clock::now();
  Composite(TemplateLayers(context, reference, ends.mirrored, seq, options), BackgroundFor(context),
            result);
  result->synthesis_seconds = Since(t0);
}

}  // namespace cmotion::repair
