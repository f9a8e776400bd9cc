// Per-part scores of a drawn person against the truth's part labels: of
// each part's truth pixels, the share the output does not cover and the
// share it covers in the wrong colours (issue 36's measure of limbs drawn
// inside the outline, where a mask's IoU sees nothing).
#pragma once

#include <vector>

#include <opencv2/core.hpp>

namespace cmotion {

/// How a pixel's colour is judged.
struct PartScoreOptions {
  /// Both frames are blurred with a Gaussian of this σ (pixels) first.
  double blur_sigma = 2.0;
  /// A covered pixel is wrongly coloured where the mean over B, G and R of
  /// the blurred frames' absolute difference exceeds this (0–255 scale).
  double colour_tolerance = 40.0;
  void Check() const;
};

/// Pixel counts of one part (group) of the truth; they add over frames and
/// cases. `uncovered` and `miscoloured` are disjoint: a miscoloured pixel is
/// covered.
struct PartCounts {
  long truth = 0;        // the part's truth pixels
  long uncovered = 0;    // … outside the output's mask
  long miscoloured = 0;  // … inside it, coloured wrongly

  PartCounts& operator+=(const PartCounts& other);
  /// Shares of `truth` (0 when it is empty).
  double UncoveredShare() const;
  double MiscolouredShare() const;
  /// Not covered or wrongly coloured: the wrongly drawn share.
  double WrongShare() const;
};

/// Adds `add` to `sum` part by part (`sum` empty: sized as `add`).
void AddPartCounts(const std::vector<PartCounts>& add, std::vector<PartCounts>* sum);

/// Counts per part of `truth_labels` (CV_8UC1: 0 none, 1 + part index for
/// parts 0 … parts − 1; other labels are left out) of the output `image` (CV_8UC3 or CV_8UC4, alpha
/// ignored) with coverage `mask` (CV_8UC1, > 127 covered) against the truth
/// frame `truth_image` (CV_8UC3/4); all of one size. Element k is part k.
std::vector<PartCounts> CountPartsDrawn(const cv::Mat& image, const cv::Mat& mask,
                                        const cv::Mat& truth_image, const cv::Mat& truth_labels,
                                        int parts, const PartScoreOptions& options = {});

/// The cover alone (a shape without colours): CountPartsDrawn's counts
/// with `miscoloured` 0.
std::vector<PartCounts> CountPartsCovered(const cv::Mat& mask, const cv::Mat& truth_labels,
                                          int parts);

}  // namespace cmotion
