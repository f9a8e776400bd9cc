// ViBe (Barnich & Van Droogenbroeck, "ViBe: A Universal Background
// Subtraction Algorithm for Video Sequences", IEEE TIP 20(6), 2011), as
// published: each pixel's model is N past values; a pixel is background
// when at least #min of them lie within R of it; the model is initialized
// from the first frame's 8-neighbourhoods and updated conservatively (only
// from background pixels), a random sample replaced with probability 1/φ,
// and with the same probability a random neighbour's model given the
// pixel's value (spatial propagation, which dissolves ghosts). Colour
// pixels are compared by their Euclidean distance in RGB.
//
// ViBe is covered by patents in some jurisdictions (its authors' University
// of Liège holds them); see the README.
#pragma once

#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

namespace cmotion {

struct VibeOptions {
  int samples = 20;      // N
  int radius = 20;       // R
  int min_matches = 2;   // #min
  int subsampling = 16;  // φ
  std::uint32_t seed = 1;
  void Check() const;
};

class Vibe {
 public:
  explicit Vibe(const VibeOptions& options = {});
  /// Classifies `frame` (CV_8UC3; the first frame initializes the model
  /// and is all background) and updates the model: CV_8UC1, 255 foreground.
  cv::Mat Apply(const cv::Mat& frame);
  /// Each pixel's background: the mean of its samples (CV_8UC3), for
  /// the foreground pixels of `mask` only (others zero).
  cv::Mat BackgroundAt(const cv::Mat& mask) const;
  bool initialized() const { return !model_.empty(); }
  /// Sample k of pixel p (BGR), as the model holds it.
  cv::Vec3b Sample(int k, cv::Point p) const;

 private:
  void Initialize(const cv::Mat& frame);
  std::uint32_t Next() {
    // xorshift32: fast and good enough for picking samples and neighbours.
    state_ ^= state_ << 13;
    state_ ^= state_ >> 17;
    state_ ^= state_ << 5;
    return state_;
  }

  int Gap();

  VibeOptions o_;
  static constexpr int kGaps = 4096;
  std::vector<int> gaps_;  // geometric gaps between updates, kGaps quantiles
  int self_gap_ = 1, neighbour_gap_ = 1;
  std::vector<cv::Mat> channels_;  // the frame's, split
  cv::Size size_;
  std::size_t pixels_ = 0;           // W * H
  std::vector<std::uint8_t> model_;  // planes: (k * 3 + c) * pixels_ + i
  std::uint32_t state_;
};

}  // namespace cmotion
