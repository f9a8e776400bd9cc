// Silhouettes from a static-camera video: a background model, the
// foreground of every frame, and one person followed through it.
#pragma once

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
};

struct SilhouetteOptions {
  BackgroundMethod method = BackgroundMethod::kMedian;
  /// kMedian: frames sampled evenly for the median.
  int median_samples = 50;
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

/// Foreground masks (CV_8UC1 0/255) of `frames` (CV_8UC3, one size).
std::vector<cv::Mat> ForegroundMasks(const std::vector<cv::Mat>& frames,
                                     const SilhouetteOptions& options = {});

struct TrackOptions {
  /// A point on the person in frame `first`.
  cv::Point seed;
  int first = 0;
  int last = -1;  // inclusive; -1: the last frame
  /// Smallest component taken as the person, pixels.
  int min_area = 80;
  /// Farthest the person's centroid may move between frames, pixels.
  double max_jump = 40;
  void Check() const;
};

struct Track {
  int first = 0;
  /// The person's mask in frames first, first + 1, …; shorter than asked
  /// when the person was lost (then `lost_at` is the first frame without).
  std::vector<cv::Mat> masks;
  int lost_at = -1;
};

/// Follows the foreground component under (or nearest, within max_jump)
/// the seed through the frames: each frame takes the component that
/// overlaps the previous mask most, else the nearest within max_jump.
/// Throws InputError ("--track") when frame `first` has no component near
/// the seed.
Track TrackPerson(const std::vector<cv::Mat>& foreground, const TrackOptions& options);

}  // namespace cmotion
