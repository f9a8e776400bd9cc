#include "cmotion/eval/metrics.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "cmotion/core/check.h"
#include "cmotion/core/error.h"
#include "cmotion/io/atomic_output.h"
#include "cmotion/io/frame_folder.h"
#include "cmotion/io/image_io.h"

namespace cmotion {
namespace fs = std::filesystem;
namespace {

cv::Mat Binary(const cv::Mat& mask) {
  CMOTION_CHECK_EQ(mask.type(), CV_8UC1);
  cv::Mat out;
  cv::threshold(mask, out, 127, 255, cv::THRESH_BINARY);
  return out;
}

// Foreground pixels with a 4-neighbour in the background (or on the image
// border).
cv::Mat BoundaryPixels(const cv::Mat& binary) {
  cv::Mat padded;
  cv::copyMakeBorder(binary, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, cv::Scalar(0));
  cv::Mat eroded;
  cv::erode(padded, eroded, cv::getStructuringElement(cv::MORPH_CROSS, cv::Size(3, 3)));
  cv::Mat boundary = padded - eroded;
  return boundary(cv::Rect(1, 1, binary.cols, binary.rows)).clone();
}

// Fraction of `from` boundary pixels within `tol` of a `to` boundary pixel.
double BoundaryHitRate(const cv::Mat& from, const cv::Mat& to, double tol) {
  const int n_from = cv::countNonZero(from);
  if (n_from == 0) return cv::countNonZero(to) == 0 ? 1.0 : 0.0;
  if (cv::countNonZero(to) == 0) return 0.0;
  cv::Mat inverted = 255 - to, dist;
  cv::distanceTransform(inverted, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  int hits = 0;
  for (int y = 0; y < from.rows; ++y) {
    const uchar* f = from.ptr<uchar>(y);
    const float* d = dist.ptr<float>(y);
    for (int x = 0; x < from.cols; ++x) {
      if (f[x] && static_cast<double>(d[x]) <= tol + 1e-6) ++hits;
    }
  }
  return static_cast<double>(hits) / n_from;
}

}  // namespace

MaskScores CompareMasks(const cv::Mat& pred_in, const cv::Mat& truth_in, double tol) {
  CMOTION_CHECK(pred_in.size() == truth_in.size()) << "mask sizes differ";
  const cv::Mat pred = Binary(pred_in), truth = Binary(truth_in);
  MaskScores s;
  cv::Mat inter, uni, xor_mask;
  cv::bitwise_and(pred, truth, inter);
  cv::bitwise_or(pred, truth, uni);
  cv::bitwise_xor(pred, truth, xor_mask);
  const long n_inter = cv::countNonZero(inter);
  const long n_union = cv::countNonZero(uni);
  s.pred_area = cv::countNonZero(pred);
  s.truth_area = cv::countNonZero(truth);
  if (n_union == 0) {
    s.iou = s.dice = s.accuracy = s.boundary_f = 1;
    return s;
  }
  s.iou = static_cast<double>(n_inter) / n_union;
  s.dice = 2.0 * n_inter / static_cast<double>(s.pred_area + s.truth_area);
  const cv::Rect box = cv::boundingRect(uni);
  s.accuracy = 1.0 - static_cast<double>(cv::countNonZero(xor_mask)) / box.area();
  const cv::Mat bp = BoundaryPixels(pred), bt = BoundaryPixels(truth);
  const double precision = BoundaryHitRate(bp, bt, tol);
  const double recall = BoundaryHitRate(bt, bp, tol);
  s.boundary_f = precision + recall > 0 ? 2 * precision * recall / (precision + recall) : 0;
  return s;
}

std::optional<double> TextureError(const cv::Mat& pred_image, const cv::Mat& truth_image,
                                   const cv::Mat& pred_mask, const cv::Mat& truth_mask) {
  CMOTION_CHECK(pred_image.size() == truth_image.size());
  CMOTION_CHECK(pred_mask.size() == truth_mask.size());
  CMOTION_CHECK(pred_image.size() == pred_mask.size());
  CMOTION_CHECK(pred_image.depth() == CV_8U && truth_image.depth() == CV_8U);
  const int pc = pred_image.channels(), tc = truth_image.channels();
  CMOTION_CHECK(pc >= 3 && tc >= 3);
  double sum = 0;
  long count = 0;
  for (int y = 0; y < pred_image.rows; ++y) {
    const uchar* p = pred_image.ptr<uchar>(y);
    const uchar* t = truth_image.ptr<uchar>(y);
    const uchar* pm = pred_mask.ptr<uchar>(y);
    const uchar* tm = truth_mask.ptr<uchar>(y);
    for (int x = 0; x < pred_image.cols; ++x) {
      if (pm[x] <= 127 || tm[x] <= 127) continue;
      for (int c = 0; c < 3; ++c) sum += std::abs(int(p[x * pc + c]) - int(t[x * tc + c]));
      ++count;
    }
  }
  if (count == 0) return std::nullopt;
  return sum / (3.0 * count);
}

cv::Mat OverlayPicture(const cv::Mat& pred_in, const cv::Mat& truth_in) {
  CMOTION_CHECK(pred_in.size() == truth_in.size());
  const cv::Mat pred = Binary(pred_in), truth = Binary(truth_in);
  cv::Mat out(pred.size(), CV_8UC3, cv::Scalar(255, 255, 255));
  for (int y = 0; y < out.rows; ++y) {
    for (int x = 0; x < out.cols; ++x) {
      const bool p = pred.at<uchar>(y, x) != 0, t = truth.at<uchar>(y, x) != 0;
      cv::Vec3b& o = out.at<cv::Vec3b>(y, x);
      if (p && t)
        o = {200, 60, 30};  // blue: both
      else if (t)
        o = {0, 0, 0};  // black: truth only
      else if (p)
        o = {30, 30, 220};  // red: prediction only
    }
  }
  return out;
}

void EvalOptions::Check() const {
  CMOTION_CHECK(boundary_tolerance_px >= 0) << "EvalOptions.boundary_tolerance_px";
}

FolderEvaluation EvaluateFolders(const fs::path& pred_dir, const fs::path& truth_dir,
                                 const EvalOptions& options) {
  options.Check();
  const std::vector<FrameEntry> truth_frames = ListFrameFolder(truth_dir);
  const std::vector<FrameEntry> pred_frames = ListFrameFolder(pred_dir);
  std::optional<OutputFolder> overlay;
  if (options.overlay_dir)
    overlay.emplace(*options.overlay_dir, std::vector<fs::path>{pred_dir, truth_dir},
                    options.force_overlay);

  auto load_mask = [](const FrameEntry& e) { return ReadMask(!e.mask.empty() ? e.mask : e.image); };
  FolderEvaluation result;
  double texture_sum = 0;
  int texture_count = 0;
  for (const FrameEntry& t : truth_frames) {
    if (options.only && !options.only(t.index)) continue;
    auto it = std::find_if(pred_frames.begin(), pred_frames.end(),
                           [&](const FrameEntry& p) { return p.index == t.index; });
    if (it == pred_frames.end()) {
      throw InputError(pred_dir.string(),
                       "has no frame " + std::to_string(t.index) + ", which the truth has");
    }
    const cv::Mat truth_mask = load_mask(t);
    const cv::Mat pred_mask = load_mask(*it);
    CheckSameSize(pred_mask, truth_mask.size(), !it->mask.empty() ? it->mask : it->image);
    FrameEvaluation f;
    f.index = t.index;
    f.scores = CompareMasks(pred_mask, truth_mask, options.boundary_tolerance_px);
    if (!t.image.empty() && !it->image.empty() && !t.mask.empty()) {
      const cv::Mat truth_image = ReadImage(t.image), pred_image = ReadImage(it->image);
      CheckSameSize(pred_image, truth_image.size(), it->image);
      f.texture_error = TextureError(pred_image, truth_image, pred_mask, truth_mask);
      if (f.texture_error) texture_sum += *f.texture_error, ++texture_count;
    }
    if (overlay) {
      char name[32];
      std::snprintf(name, sizeof(name), "overlay_%04d.png", t.index);
      WritePng(*overlay / name, OverlayPicture(pred_mask, truth_mask));
    }
    MaskScores& m = result.mean;
    m.iou += f.scores.iou, m.dice += f.scores.dice, m.accuracy += f.scores.accuracy;
    m.boundary_f += f.scores.boundary_f;
    m.truth_area += f.scores.truth_area, m.pred_area += f.scores.pred_area;
    if (result.worst_index < 0 || f.scores.iou < result.worst_iou) {
      result.worst_iou = f.scores.iou, result.worst_index = f.index;
    }
    result.frames.push_back(f);
  }
  if (result.frames.empty()) {
    throw InputError(
        truth_dir.string(),
        "has no frame to score" + std::string(options.only ? " in the frames asked" : ""));
  }
  const double n = static_cast<double>(result.frames.size());
  result.mean.iou /= n, result.mean.dice /= n, result.mean.accuracy /= n;
  result.mean.boundary_f /= n;
  if (texture_count > 0) result.mean_texture_error = texture_sum / texture_count;
  if (overlay) overlay->Commit();
  return result;
}

double PsnrInside(const cv::Mat& a, const cv::Mat& b, const cv::Mat& mask) {
  CMOTION_CHECK(a.type() == CV_8UC3 && b.type() == CV_8UC3 && a.size() == b.size() &&
                mask.type() == CV_8UC1 && mask.size() == a.size());
  const int count = cv::countNonZero(mask);
  CMOTION_CHECK_GT(count, 0) << "PsnrInside: an empty mask";
  cv::Mat diff;
  cv::absdiff(a, b, diff);
  diff.convertTo(diff, CV_32FC3);
  diff = diff.mul(diff);
  diff.setTo(cv::Scalar::all(0), mask == 0);
  const cv::Scalar sum = cv::sum(diff);
  const double mse = (sum[0] + sum[1] + sum[2]) / (3.0 * count);
  return 10 * std::log10(255.0 * 255.0 / std::max(mse, 1e-10));
}

}  // namespace cmotion
