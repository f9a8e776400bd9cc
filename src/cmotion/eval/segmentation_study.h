// The background models measured on a video with truth: figure-generator
// people walking across a real background (e.g. the person-free median of
// a static-camera video), at several depths and speeds, both ways, with
// cast shadows, sensor noise and a slow change of light; each method's
// F-measure against the truth masks and its speed.
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "cmotion/segment/silhouettes.h"

namespace cmotion {

struct SegmentationVideoOptions {
  int frames = 200;
  int people = 5;
  double noise_sigma = 4;        // per channel, per frame
  double light_end = 0.85;       // the light's gain at the last frame (1 at the first)
  double shadow_darkness = 0.6;  // a cast shadow multiplies the ground by this
  unsigned seed = 7;
};

struct SegmentationVideo {
  std::vector<cv::Mat> frames;  // CV_8UC3, the background's size
  std::vector<cv::Mat> truth;   // CV_8UC1 0/255: the people
};

/// People walking over `background` (CV_8UC3).
SegmentationVideo MakeSegmentationVideo(const cv::Mat& background,
                                        const SegmentationVideoOptions& options = {});

struct SegmentationScore {
  std::string method;
  double precision = 0, recall = 0, f_measure = 0;  // over every pixel of every frame
  double worst_f = 1;                               // the worst frame's F (people in view)
  double frames_per_second = 0;                     // both passes, one thread
};

/// Each method's masks against the truth.
std::vector<SegmentationScore> MeasureSegmentation(const SegmentationVideo& video,
                                                   const std::vector<BackgroundMethod>& methods,
                                                   const SilhouetteOptions& options = {});

}  // namespace cmotion
