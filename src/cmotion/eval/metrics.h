// Mask and texture metrics against ground truth (see docs/paper-map.md for
// the definition of the paper's "accuracy").
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace cmotion {

/// Scores of one predicted mask against its truth (both CV_8UC1, same size,
/// foreground > 127).
struct MaskScores {
  double iou = 0;         // |P ∩ T| / |P ∪ T|; 1 when both are empty
  double dice = 0;        // 2 |P ∩ T| / (|P| + |T|); 1 when both are empty
  double accuracy = 0;    // paper's accuracy: 1 - |P △ T| / |bbox(P ∪ T)|
  double boundary_f = 0;  // F-score of boundary pixels within the tolerance
  long truth_area = 0;
  long pred_area = 0;
};

/// Compares `pred` with `truth`; boundary pixels match within
/// `boundary_tolerance_px` (Euclidean).
MaskScores CompareMasks(const cv::Mat& pred, const cv::Mat& truth,
                        double boundary_tolerance_px = 2.0);

/// Mean absolute difference of the colour channels (0..255 scale) over the
/// pixels inside both masks; nullopt when they do not overlap. Images are
/// CV_8UC3 or CV_8UC4 (alpha ignored).
std::optional<double> TextureError(const cv::Mat& pred_image, const cv::Mat& truth_image,
                                   const cv::Mat& pred_mask, const cv::Mat& truth_mask);

/// PSNR (dB, peak 255) of `a` against `b` (both CV_8UC3) over the pixels
/// where `mask` (CV_8UC1) is set; the mask must not be empty.
double PsnrInside(const cv::Mat& a, const cv::Mat& b, const cv::Mat& mask);

/// The paper's Fig. 14 picture: truth only black, prediction only red, both
/// blue, neither white (CV_8UC3).
cv::Mat OverlayPicture(const cv::Mat& pred, const cv::Mat& truth);

struct FrameEvaluation {
  int index = 0;
  MaskScores scores;
  std::optional<double> texture_error;
};

struct FolderEvaluation {
  std::vector<FrameEvaluation> frames;
  MaskScores mean;  // areas are sums
  std::optional<double> mean_texture_error;
  double worst_iou = 1;
  int worst_index = -1;
};

struct EvalOptions {
  double boundary_tolerance_px = 2.0;
  /// When set, one overlay_NNNN.png per frame is written there.
  std::optional<std::filesystem::path> overlay_dir;
  /// Replace an existing overlay folder even if it holds foreign files.
  bool force_overlay = false;
  /// Only the truth frames whose index this returns true for are scored
  /// (empty: every one).
  std::function<bool(int)> only;
  void Check() const;
};

/// Evaluates every truth frame against the prediction frame of the same
/// index. Throws InputError when a truth frame has no prediction or sizes
/// differ.
FolderEvaluation EvaluateFolders(const std::filesystem::path& pred_dir,
                                 const std::filesystem::path& truth_dir,
                                 const EvalOptions& options = {});

}  // namespace cmotion
