// animate (the paper's motion extrapolation, §II.B, Fig. 1): a still photo
// of a person plus someone else's reference motion (masks) gives the person
// in the photo performing that motion, with their own texture. The stages
// are in pipeline/animate/, one a file; AnimateTo runs them in order.
#pragma once

#include <functional>
#include <vector>

#include <opencv2/core.hpp>

#include "cmotion/io/cropped_masks.h"
#include "cmotion/pipeline/animate/options.h"
#include "cmotion/pipeline/animate/photo.h"
#include "cmotion/pipeline/animate/reference.h"
#include "cmotion/pipeline/animate/report.h"
#include "cmotion/pipeline/animate/result.h"
#include "cmotion/pipeline/animate/sink.h"
#include "cmotion/pipeline/animate/timing.h"

namespace cmotion {

/// Animates the person of `photo` (CV_8UC3/4) with foreground `photo_mask`
/// (CV_8UC1) by the motion of `reference` (masks of one size, frame 0 first),
/// from reference frame `options.start` on. Frame 0 is the person as in the
/// photo; frame t moves the photo's contour with the reference from its
/// start frame to start + t (shape synthesis, synth/shape_synthesis.h), the
/// mesh follows by ARAP and the texture by barycentric transfer from the
/// photo. `reference_images` (empty, or one CV_8UC3/4 frame per mask, of
/// the masks' size): the reference's colours, which join the matching of
/// its frames to one another (CorrespondenceOptions::appearance_weight).
/// `progress` (may be empty) is called after each frame with (done, total).
AnimateResult Animate(const cv::Mat& photo, const cv::Mat& photo_mask,
                      const std::vector<cv::Mat>& reference,
                      const std::vector<cv::Mat>& reference_images, const AnimateOptions& options,
                      const std::function<void(int, int)>& progress = {});

/// Animate, each frame handed to `sink` as it is made and not kept
/// (`frames` and `masks` of the result stay empty): memory grows with the
/// frame size, not the number of frames. Frames are made
/// AnimateOptions::threads at a time; the output is the same for any count.
AnimateResult AnimateTo(const cv::Mat& photo, const cv::Mat& photo_mask,
                        const std::vector<cv::Mat>& reference,
                        const std::vector<cv::Mat>& reference_images, const AnimateOptions& options,
                        const FrameSink& sink, const std::function<void(int, int)>& progress = {});

/// AnimateTo with the reference's colour frames read as they are needed
/// and its masks held cropped (each made whole again while it is used):
/// what the run holds of the reference is the person's boxes.
/// `before_frames` (may be empty) is called once before the first frame
/// with the result as far as it is known then (all but the frames' checks,
/// leaves_picture_at and the frames' timings); what it throws ends the run.
AnimateResult AnimateTo(const cv::Mat& photo, const cv::Mat& photo_mask,
                        const CroppedMasks& reference, const ReferenceImages& reference_images,
                        const AnimateOptions& options, const FrameSink& sink,
                        const std::function<void(int, int)>& progress = {},
                        const std::function<void(const AnimateResult&)>& before_frames = {});

}  // namespace cmotion
