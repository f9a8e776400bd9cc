// The reference motion of a repair, described once for every gap.
#pragma once

#include <memory>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace cmotion {

/// The reference motion, described once for every gap: masks (CV_8UC1, one
/// size), their colour frames (empty, or one CV_8UC3/4 per mask), and each
/// frame's contour shape contexts for eq. 16.
class RepairReference {
 public:
  /// `threads`: for describing the frames (0: every core).
  RepairReference(std::vector<cv::Mat> masks, std::vector<cv::Mat> images, int points,
                  int threads = 0);
  int frames() const { return static_cast<int>(masks_.size()); }
  const std::vector<cv::Mat>& masks() const { return masks_; }
  const std::vector<cv::Mat>& images() const { return images_; }
  /// Frame t's shape contexts, of its mask as it is or mirrored left to right.
  const Eigen::MatrixXd& histograms(int t, bool mirrored = false) const {
    return mirrored ? mirrored_histograms_[t] : histograms_[t];
  }
  /// Each frame's silhouette height, pixels.
  const std::vector<double>& heights() const { return heights_; }

  /// The reference's frames as templates (kXu2008): at most 80, evenly
  /// spread, and their eq. 16 distances to one another; computed once per
  /// orientation, on first use (thread-safe).
  struct Templates {
    std::vector<int> frames;
    std::vector<std::vector<double>> distances;
  };
  const Templates& templates(bool mirrored, int threads = 0) const;

 private:
  std::vector<cv::Mat> masks_, images_;
  std::vector<Eigen::MatrixXd> histograms_, mirrored_histograms_;
  std::vector<double> heights_;
  struct TemplateCache;
  std::shared_ptr<TemplateCache> cache_;
};

}  // namespace cmotion
