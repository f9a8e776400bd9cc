#include "cmotion/pipeline/repair/synthesis.h"

#include <opencv2/core.hpp>

#include "cmotion/pipeline/animate.h"
#include "cmotion/pipeline/repair/blend.h"
#include "cmotion/pipeline/repair/layers.h"

namespace cmotion::repair {
namespace {

// The person's travel per frame forward in time over a side's context frames
// (nearest first), from their mask centroids; none with one frame.
cv::Point2d TravelPerFrame(const std::vector<ClipFrame>& side) {
  if (side.size() < 2) return {0, 0};
  const ClipFrame &near = side.front(), &far = side.back();
  return (Centroid(near.mask) - Centroid(far.mask)) * (1.0 / (near.index - far.index));
}

// Layers 1..count of `layers` (layer 0: the person as in its frame) moved so
// that their mean travel per frame is `travel` (a one-sided gap has no far
// frame to carry the synthesis onto: the travel of the frames before it,
// where the reference's own, scaled, would drift).
std::vector<cv::Mat> WithTravel(const std::vector<cv::Mat>& layers, cv::Point2d travel, int count) {
  const cv::Point2d c0 = Centroid(Alpha(layers[0]) > 127);
  const cv::Point2d synth = (Centroid(Alpha(layers[count]) > 127) - c0) * (1.0 / count);
  std::vector<cv::Mat> out;
  for (int k = 1; k <= count; ++k) out.push_back(Shifted(layers[k], (travel - synth) * k));
  return out;
}

// The span's times: from its start at `rate` reference frames a clip frame,
// to M_e's own time (one past the gap) when there is one.
std::vector<double> SpanTimes(const SpanChoice& span, int count, bool two_sided) {
  std::vector<double> times;
  for (int k = 0; k <= count + (two_sided ? 1 : 0); ++k) times.push_back(k * span.rate);
  return times;
}

// Forward from M_s, gap frames 1..count. Two-sided: the end of the
// synthesis carried onto M_e (the offset between where it puts the person
// at M_e's time and where M_e has them, spread along the gap); one-sided:
// at the travel of the frames before the gap.
std::vector<cv::Mat> Forward(const GapContext& context, const RepairReference& reference,
                             bool mirrored, const SpanChoice& span,
                             const std::vector<double>& times, const RepairOptions& options) {
  const int count = context.gap.length();
  const std::vector<cv::Mat> f = SynthesizedLayers(context.before[0], reference, mirrored,
                                                   span.start, span.end, times, options);
  if (context.after.empty()) return WithTravel(f, TravelPerFrame(context.before), count);
  std::vector<cv::Mat> forward;
  const cv::Point2d off = Centroid(context.after[0].mask) - Centroid(Alpha(f[count + 1]) > 127);
  for (int k = 1; k <= count; ++k) forward.push_back(Shifted(f[k], off * (k / (count + 1.0))));
  return forward;
}

// Backward from M_e, gap frames 1..count (in time order), carried onto M_s
// alike, or at the travel of the frames after the gap (running the other way).
std::vector<cv::Mat> Backward(const GapContext& context, const RepairReference& reference,
                              bool mirrored, const SpanChoice& span,
                              const std::vector<double>& times, const RepairOptions& options) {
  const int count = context.gap.length();
  const bool two_sided = !context.before.empty();
  std::vector<cv::Mat> b = SynthesizedLayers(context.after[0], reference, mirrored, span.end,
                                             span.start, times, options);
  // b[j]: j clip frames before M_e, i.e. gap frame count - j.
  if (!two_sided) {
    b = WithTravel(b, -TravelPerFrame(context.after), count);
    b.insert(b.begin(), cv::Mat());  // b[j] again at j = 1..count
  }
  std::vector<cv::Mat> backward;
  for (int k = 1; k <= count; ++k) {
    const int j = count + 1 - k;
    cv::Point2d off(0, 0);
    if (two_sided) {
      off = (Centroid(context.before[0].mask) - Centroid(Alpha(b[count + 1]) > 127)) *
            (j / (count + 1.0));
    }
    backward.push_back(Shifted(b[j], off));
  }
  return backward;
}

}  // namespace

std::vector<cv::Mat> SynthesizedLayers(const ClipFrame& from, const RepairReference& reference,
                                       bool mirrored, int first, int last,
                                       const std::vector<double>& times,
                                       const RepairOptions& options) {
  std::vector<cv::Mat> masks, images;
  const int step = last >= first ? 1 : -1;
  auto oriented = [mirrored](const cv::Mat& m) {
    if (!mirrored) return m;
    cv::Mat flipped;
    cv::flip(m, flipped, 1);
    return flipped;
  };
  for (int t = first;; t += step) {
    masks.push_back(oriented(reference.masks()[t]));
    if (!reference.images().empty()) images.push_back(oriented(reference.images()[t]));
    if (t == last) break;
  }
  AnimateOptions a = options.animate;
  a.points = options.points;
  a.start = 0;
  a.times = times;
  a.background = BackgroundMode::kTransparent;
  a.loop = false;  // the span's times are chosen by the search
  a.pose_check = false;
  return Animate(from.image, from.mask, masks, images, a).frames;
}

std::vector<cv::Mat> SynthesizeAcrossGap(const GapContext& context,
                                         const RepairReference& reference, bool mirrored,
                                         const SpanChoice& span, const RepairOptions& options) {
  const bool two_sided = !context.before.empty() && !context.after.empty();
  const std::vector<double> times = SpanTimes(span, context.gap.length(), two_sided);
  std::vector<cv::Mat> forward, backward;
  if (!context.before.empty()) {
    forward = Forward(context, reference, mirrored, span, times, options);
  }
  if (!context.after.empty() && (options.blend || context.before.empty())) {
    backward = Backward(context, reference, mirrored, span, times, options);
  }
  if (!forward.empty() && !backward.empty()) return BlendAcrossGap(forward, backward);
  return forward.empty() ? backward : forward;
}

}  // namespace cmotion::repair
