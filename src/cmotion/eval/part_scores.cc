#include "cmotion/eval/part_scores.h"

#include <cstdlib>

#include <opencv2/imgproc.hpp>

#include "cmotion/core/check.h"

namespace cmotion {
namespace {

// `image` as BGR, blurred by a Gaussian of σ `sigma`.
cv::Mat BlurredBgr(const cv::Mat& image, double sigma) {
  CMOTION_CHECK(image.type() == CV_8UC3 || image.type() == CV_8UC4)
      << "CountPartsDrawn: CV_8UC3 or CV_8UC4 frames";
  cv::Mat bgr;
  if (image.channels() == 4) {
    cv::cvtColor(image, bgr, cv::COLOR_BGRA2BGR);
  } else {
    bgr = image;
  }
  cv::Mat blurred;
  cv::GaussianBlur(bgr, blurred, cv::Size(0, 0), sigma);
  return blurred;
}

void CheckLabels(const cv::Mat& mask, const cv::Mat& truth_labels, int parts) {
  CMOTION_CHECK(parts >= 1 && parts < 256) << "CountPartsDrawn: parts " << parts;
  CMOTION_CHECK(mask.type() == CV_8UC1 && truth_labels.type() == CV_8UC1)
      << "CountPartsDrawn: CV_8UC1 mask and labels";
  CMOTION_CHECK(mask.size() == truth_labels.size()) << "CountPartsDrawn: frames of one size";
}

}  // namespace

void PartScoreOptions::Check() const {
  CMOTION_CHECK(blur_sigma > 0 && blur_sigma < 100) << "PartScoreOptions.blur_sigma";
  CMOTION_CHECK(colour_tolerance >= 0 && colour_tolerance <= 255)
      << "PartScoreOptions.colour_tolerance";
}

PartCounts& PartCounts::operator+=(const PartCounts& other) {
  truth += other.truth;
  uncovered += other.uncovered;
  miscoloured += other.miscoloured;
  return *this;
}

double PartCounts::UncoveredShare() const {
  return truth > 0 ? static_cast<double>(uncovered) / truth : 0.0;
}

double PartCounts::MiscolouredShare() const {
  return truth > 0 ? static_cast<double>(miscoloured) / truth : 0.0;
}

double PartCounts::WrongShare() const {
  return truth > 0 ? static_cast<double>(uncovered + miscoloured) / truth : 0.0;
}

void AddPartCounts(const std::vector<PartCounts>& add, std::vector<PartCounts>* sum) {
  if (sum->empty()) sum->resize(add.size());
  CMOTION_CHECK(sum->size() == add.size()) << "AddPartCounts: " << add.size() << " parts";
  for (std::size_t k = 0; k < add.size(); ++k) (*sum)[k] += add[k];
}

std::vector<PartCounts> CountPartsDrawn(const cv::Mat& image, const cv::Mat& mask,
                                        const cv::Mat& truth_image, const cv::Mat& truth_labels,
                                        int parts, const PartScoreOptions& options) {
  options.Check();
  CheckLabels(mask, truth_labels, parts);
  const cv::Size size = truth_labels.size();
  CMOTION_CHECK(image.size() == size && truth_image.size() == size)
      << "CountPartsDrawn: frames of one size";
  const cv::Mat drawn = BlurredBgr(image, options.blur_sigma);
  const cv::Mat truth = BlurredBgr(truth_image, options.blur_sigma);
  // Mean over three channels above the tolerance: their sum above 3 times it.
  const double limit = 3 * options.colour_tolerance;
  std::vector<PartCounts> counts(parts);
  for (int y = 0; y < size.height; ++y) {
    const uchar* label = truth_labels.ptr<uchar>(y);
    const uchar* covered = mask.ptr<uchar>(y);
    const cv::Vec3b* a = drawn.ptr<cv::Vec3b>(y);
    const cv::Vec3b* b = truth.ptr<cv::Vec3b>(y);
    for (int x = 0; x < size.width; ++x) {
      if (label[x] == 0 || label[x] > parts) continue;
      PartCounts& c = counts[label[x] - 1];
      ++c.truth;
      if (covered[x] <= 127) {
        ++c.uncovered;
        continue;
      }
      const int difference =
          std::abs(a[x][0] - b[x][0]) + std::abs(a[x][1] - b[x][1]) + std::abs(a[x][2] - b[x][2]);
      if (difference > limit) ++c.miscoloured;
    }
  }
  return counts;
}

std::vector<PartCounts> CountPartsCovered(const cv::Mat& mask, const cv::Mat& truth_labels,
                                          int parts) {
  CheckLabels(mask, truth_labels, parts);
  std::vector<PartCounts> counts(parts);
  for (int y = 0; y < mask.rows; ++y) {
    const uchar* label = truth_labels.ptr<uchar>(y);
    const uchar* covered = mask.ptr<uchar>(y);
    for (int x = 0; x < mask.cols; ++x) {
      if (label[x] == 0 || label[x] > parts) continue;
      PartCounts& c = counts[label[x] - 1];
      ++c.truth;
      c.uncovered += covered[x] <= 127;
    }
  }
  return counts;
}

}  // namespace cmotion
