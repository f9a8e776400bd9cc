// Silhouettes from a static-camera video: a background model, the
// foreground of every frame, and one person followed through it.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace cmotion {

enum class BackgroundMethod {
  /// Per-pixel median of frames sampled over the whole video: a walker who
  /// crosses the scene is never part of it.
  kMedian,
  kMog2,  // OpenCV's adaptive Gaussian mixture (shadows dropped)
  kKnn,   // OpenCV's k-nearest-neighbour model (shadows dropped)
  /// ViBe (segment/vibe.h), initialized from the median of the first
  /// frames (so that people in frame 0 leave no ghost) and warmed up on
  /// them; shadows suppressed.
  kVibe,
};
std::vector<std::string> BackgroundMethodNames();
/// Throws InputError("--method") for an unknown name.
BackgroundMethod BackgroundMethodByName(const std::string& name);
std::string BackgroundMethodName(BackgroundMethod method);

struct SilhouetteOptions {
  /// The command line's default is kVibe (docs/notes/segmentation.md).
  BackgroundMethod method = BackgroundMethod::kMedian;
  /// kMedian: frames sampled evenly for the median.
  int median_samples = 50;
  /// kMedian, kVibe: the background, when known (CV_8UC3, the frames'
  /// size): a clean plate of the scene, or the median of frames sampled
  /// over a whole video of which only some frames are segmented. kMedian
  /// subtracts it; kVibe starts its model from it (no warm-up). Empty: the
  /// median of the frames given (kMedian), of the first frames (kVibe).
  cv::Mat background;
  /// kVibe: frames played backwards first to warm the model up.
  int warmup_frames = 100;
  /// kVibe: foreground pixels darker than the background by a factor in
  /// [shadow_low, shadow_high] with its chromaticity (within
  /// shadow_chroma) are shadows, so background; shadow_high 0: kept.
  double shadow_low = 0.5, shadow_high = 0.92, shadow_chroma = 0.03;
  /// kMedian: a pixel is foreground when its largest channel difference to
  /// the background exceeds this; 0: max(15, 5 robust deviations of the
  /// frame's differences).
  double threshold = 0;
  /// Morphology: opening (specks) and closing (gaps) radii, pixels.
  int open_radius = 1;
  int close_radius = 2;
  void Check() const;
};

/// The per-pixel, per-channel median of `frames` (CV_8UC3, one size; at
/// least one): a static camera's background when the people in the frames
/// move (each pixel shows the background in most of them).
cv::Mat MedianImage(const std::vector<cv::Mat>& frames);

/// The foreground of `frame` against a known `background` (both CV_8UC3, one
/// size) by the kMedian rule of `options`: the largest channel difference
/// over the threshold, cleaned by the morphology.
cv::Mat ForegroundAgainst(const cv::Mat& frame, const cv::Mat& background,
                          const SilhouetteOptions& options = {});

/// The largest 8-connected component of `mask` (CV_8UC1 0/255), its holes
/// filled; empty (all zero) when the mask is.
cv::Mat LargestComponent(const cv::Mat& mask);

/// `mask` (CV_8UC1 0/255) with the pixels of `frame` that look like a
/// shadow on `background` (options.shadow_*) cleared.
cv::Mat SuppressShadows(const cv::Mat& mask, const cv::Mat& frame, const cv::Mat& background,
                        const SilhouetteOptions& options);

/// The foreground of a video seen in two passes, so that no frame need be
/// held: Learn() every frame (or those of the range to segment) in order,
/// then Apply() each in order. kMedian learns its background from
/// `median_samples` frames evenly spread over the `frames` learnt (unless
/// options.background is given); kMog2/kKnn learn their model over every
/// frame and then classify with learning off; kVibe keeps the first
/// `warmup_frames` learnt, initializes from their median, warms up on them,
/// then runs forward as published.
class ForegroundStream {
 public:
  ForegroundStream(const SilhouetteOptions& options, int frames);
  ~ForegroundStream();
  ForegroundStream(const ForegroundStream&) = delete;
  ForegroundStream& operator=(const ForegroundStream&) = delete;
  /// Frame `k` of the 0..frames-1 to segment (CV_8UC3, one size).
  void Learn(int k, const cv::Mat& frame);
  /// Its foreground (CV_8UC1 0/255), cleaned; frames in order.
  cv::Mat Apply(const cv::Mat& frame);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Foreground masks (CV_8UC1 0/255) of `frames` (CV_8UC3, one size).
std::vector<cv::Mat> ForegroundMasks(const std::vector<cv::Mat>& frames,
                                     const SilhouetteOptions& options = {});

}  // namespace cmotion
