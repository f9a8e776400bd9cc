// The person-in-a-photo finder measured where the truth is known: the
// figure generator's people (every motion, several bodies and sizes)
// pasted over real photos' backgrounds. Per detector: how often it finds
// the person; and GrabCut's mask from a box (the truth's, with a margin,
// and the detected one) against the true mask.
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace cmotion {

struct PhotoPersonStudyOptions {
  std::vector<cv::Mat> backgrounds;  // CV_8UC3, any sizes
  std::vector<std::string> motions;  // empty: every motion
  std::vector<std::string> bodies = {"adult", "child", "stocky"};
  /// The person's height as a share of the photo's.
  std::vector<double> heights = {0.5, 0.8};
  int frame = 10;  // which frame of each motion is the photo's pose
};

struct PhotoPersonStudyRow {
  std::string detectors;  // "hog", …, "all" (the default order)
  int cases = 0;
  int found = 0;       // a body box over the truth's (IoU > 0.3)
  double cut_iou = 0;  // mean IoU of the whole chain's mask where found
  double worst_cut = 1;
};

struct PhotoPersonStudy {
  std::vector<PhotoPersonStudyRow> rows;
  double box_cut_iou = 0;  // GrabCut from the true box with a 10% margin: mean IoU
  double box_cut_worst = 1;
  int box_cut_refused = 0;
  int cases = 0;
};

PhotoPersonStudy MeasurePhotoPerson(const PhotoPersonStudyOptions& options);

}  // namespace cmotion
