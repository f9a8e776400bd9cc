#include "cmotion/pipeline/animate.h"

#include <chrono>

#include "cmotion/core/check.h"
#include "cmotion/core/error.h"
#include "cmotion/core/parallel.h"
#include "cmotion/pipeline/animate/canvas.h"
#include "cmotion/pipeline/animate/carving.h"
#include "cmotion/pipeline/animate/chain.h"
#include "cmotion/pipeline/animate/check.h"
#include "cmotion/pipeline/animate/composite.h"
#include "cmotion/pipeline/animate/frame.h"
#include "cmotion/pipeline/animate/mesh.h"
#include "cmotion/pipeline/animate/start.h"
#include "cmotion/pipeline/animate/synthesis.h"

namespace cmotion {
namespace {

using Clock = std::chrono::steady_clock;

double Since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

void CheckInputs(const cv::Mat& photo, const cv::Mat& photo_mask, const CroppedMasks& reference,
                 const ReferenceImages& reference_images, const AnimateOptions& options) {
  options.Check();
  CMOTION_CHECK(photo.type() == CV_8UC3 || photo.type() == CV_8UC4);
  CMOTION_CHECK(photo_mask.type() == CV_8UC1 && photo_mask.size() == photo.size());
  CMOTION_CHECK(options.background_image.empty() ||
                (options.background_image.type() == CV_8UC3 &&
                 options.background_image.size() == photo.size()))
      << "AnimateOptions.background_image: CV_8UC3, the photo's size";
  if (reference.size() < 2) throw InputError("--reference", "needs at least two frames");
  CMOTION_CHECK(reference_images.count == 0 ||
                reference_images.count == static_cast<int>(reference.size()))
      << "one reference image per mask";
}

// What the frames are made from, as far as it depends on the photo: the
// photo, the start, the reference's frames from it on, their trajectories
// and timing, and the photo matched onto the start frame.
struct Plan {
  PreparedPhoto photo;
  StartChoice start;
  DescribedReference reference;
  ChainedMotion motion;
  Timeline timeline;
  PhotoOnReference match;
};

// The reference's trajectories from `plan`'s start on, and their timing.
void PlanMotion(DescribedReference* all, int frame_width, const AnimateOptions& options,
                int threads, AnimateTimings* tm, Plan* plan) {
  plan->reference = FromStart(all, plan->start.start, options.canvas_fit);
  plan->motion = ChainMotion(plan->reference, options, frame_width, threads, tm);
  const auto t0 = Clock::now();
  plan->timeline = TimeMotion(plan->motion.trajectories, options);
  tm->manifold += Since(t0);
}

// The start (eq. 16), the trajectories (§II.A.2) and their timing, and the
// photo's contour matched onto the start frame, for `photo`; `all`: every
// reference frame described (moved into the plan unless the canvas may
// grow).
Plan MakePlan(PreparedPhoto photo, DescribedReference* all, int frame_width,
              const AnimateOptions& options, int threads, AnimateTimings* tm) {
  Plan plan;
  plan.photo = std::move(photo);
  const auto t0 = Clock::now();
  plan.start = ChooseStart(plan.photo.described, all->described, options, threads);
  PlanMotion(all, frame_width, options, threads, tm, &plan);
  plan.match = MatchPhoto(plan.photo, plan.reference, options);
  tm->correspondence = Since(t0) - tm->manifold;
  return plan;
}

// The run moved onto a canvas grown by `padding`: the photo's stages made
// again on the padded photo (its contour, so every target, moves with the
// padding); the reference's again only if the padded photo's start differs.
void MoveOntoCanvas(const CanvasPadding& padding, DescribedReference* all, int frame_width,
                    const AnimateOptions& options, int threads, AnimateTimings* tm, Plan* plan) {
  const PaddedPhoto padded = PadPhoto(plan->photo, padding, options);
  plan->photo = PreparePhoto(padded.image, padded.mask, padded.options, threads);
  const int start_before = plan->start.start;
  plan->start = ChooseStart(plan->photo.described, all->described, padded.options, threads);
  if (plan->start.start != start_before) {
    PlanMotion(all, frame_width, padded.options, threads, tm, plan);
  }
  plan->match = MatchPhoto(plan->photo, plan->reference, padded.options);
}

// What the run knows before its frames.
void Report(const Plan& plan, const Carver& carver, const CanvasPadding& padding,
            AnimateResult* result) {
  result->frame_count = plan.timeline.size();
  result->frame_size = plan.photo.size();
  result->start = plan.start.start;
  result->start_distances = plan.start.distances;
  result->nearest_frame = plan.start.nearest;
  result->outline_mismatch =
      plan.match.synthesizer->BeyondLeverLimits(plan.timeline.trajectories[0]);
  result->carve_inner_margin = carver.inner_margin();
  result->perspective = plan.motion.perspective;
  result->canvas_offset = padding.offset();
  result->cycle = plan.timeline.cycle;
  result->looped = plan.timeline.looped;
  result->held_from = plan.timeline.held_from;
}

}  // namespace

AnimateResult Animate(const cv::Mat& photo, const cv::Mat& photo_mask,
                      const std::vector<cv::Mat>& reference,
                      const std::vector<cv::Mat>& reference_images, const AnimateOptions& options,
                      const std::function<void(int, int)>& progress) {
  std::vector<cv::Mat> frames, masks;
  AnimateResult result = AnimateTo(
      photo, photo_mask, reference, reference_images, options,
      [&](int, const cv::Mat& frame, const cv::Mat& mask) {
        frames.push_back(frame);
        masks.push_back(mask);
      },
      progress);
  result.frames = std::move(frames);
  result.masks = std::move(masks);
  return result;
}

AnimateResult AnimateTo(const cv::Mat& photo, const cv::Mat& photo_mask,
                        const std::vector<cv::Mat>& reference,
                        const std::vector<cv::Mat>& reference_images, const AnimateOptions& options,
                        const FrameSink& sink, const std::function<void(int, int)>& progress) {
  return AnimateTo(photo, photo_mask, CroppedMasks(reference), HeldImages(reference_images),
                   options, sink, progress);
}

// Paper Fig. 1: S_1 and the reference's M_t, the start (eq. 16), the
// trajectories, S_1 matched onto M_0 and each S_t synthesized; the canvas;
// the mesh and ARAP (eq. 12-13), the texture (eq. 14-15), the carving, the
// composite, frame by frame to the sink.
AnimateResult AnimateTo(const cv::Mat& photo, const cv::Mat& photo_mask,
                        const CroppedMasks& reference, const ReferenceImages& reference_images,
                        const AnimateOptions& options, const FrameSink& sink,
                        const std::function<void(int, int)>& progress,
                        const std::function<void(const AnimateResult&)>& before_frames) {
  CheckInputs(photo, photo_mask, reference, reference_images, options);
  const int threads = ThreadCount(options.threads);
  AnimateResult result;
  AnimateTimings& tm = result.timings;
  // The photo prepared (its background begun) and the reference described.
  PreparedPhoto prepared = PreparePhoto(photo, photo_mask, options, threads);
  DescribedReference all = DescribeReference(reference, reference_images, options, threads, &tm);
  // The start, the trajectories and their timing, the photo on M_0.
  const int width = reference.frame_size().width;
  Plan plan = MakePlan(std::move(prepared), &all, width, options, threads, &tm);
  // The canvas, grown to hold every frame's S_t when asked.
  const CanvasPadding padding = options.canvas_fit
                                    ? FitCanvas(plan.match, plan.timeline, plan.photo.size())
                                    : CanvasPadding{};
  if (padding.grows()) MoveOntoCanvas(padding, &all, width, options, threads, &tm, &plan);
  all = DescribedReference{};
  // What every frame is made from: the mesh and its ARAP factorization,
  // the carving, the background, the reference's figures for the check.
  const PhotoMesh mesh(plan.photo.contour, &tm);
  const Carver carver(reference, plan.reference, plan.photo, plan.match, plan.timeline,
                      plan.motion.perspective, options);
  const Backdrop backdrop = WaitForBackdrop(plan.photo, &tm);
  const std::vector<SilhouetteFigures> figures =
      ReferenceFigures(reference, plan.start.start, plan.reference.size(), threads);
  const FrameInputs inputs{options, plan.photo, plan.match, plan.timeline,
                           mesh,    carver,     backdrop,   figures};
  // The frames, each made on its own and handed to the sink in order.
  Report(plan, carver, padding, &result);
  if (before_frames) before_frames(result);
  const auto frames_from = Clock::now();
  StreamFrames(
      plan.timeline.size(), threads, [&](int t) { return MakeFrame(inputs, t); }, sink, progress,
      &result);
  tm.frames = Since(frames_from);
  return result;
}

}  // namespace cmotion
