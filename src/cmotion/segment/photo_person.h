// The person in a still photo, without a mask from the user: found by
// detectors that need no download (OpenCV's HOG people detector and the
// Haar cascades of Debian's opencv-data: full body, upper body, face, the
// last two giving the body's box by proportion), then cut out by GrabCut in
// that box, iterated until stable, the component at the box's middle kept,
// and refused when implausible.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace cmotion {

/// Where Debian's opencv-data puts the Haar cascades.
std::filesystem::path DefaultCascadeFolder();

struct PersonDetection {
  cv::Rect box;          // the whole body's box, in the photo
  std::string detector;  // "hog", "fullbody", "upperbody", "face"
  cv::Rect found;        // what the detector itself found (for upperbody, face: less than the body)
};

struct DetectOptions {
  /// The detectors tried, in order of trust; a body from a later one is
  /// added only where no earlier one found a body.
  std::vector<std::string> detectors = {"hog", "fullbody", "upperbody", "face"};
  std::filesystem::path cascades = DefaultCascadeFolder();
  /// The photo is scaled so that its longer side is at most this (and a
  /// small photo scaled up so that a person filling its height is at
  /// least the HOG window's 128 pixels tall).
  int max_side = 800;
  void Check() const;
};

/// Every person found, largest body first. Throws InputError("--cascades")
/// when a cascade a detector needs cannot be read.
std::vector<PersonDetection> DetectPeople(const cv::Mat& bgr, const DetectOptions& options = {});

struct CutOptions {
  int max_iterations = 12;
  /// GrabCut stops when fewer than this share of the box's pixels change.
  double stable = 0.002;
  /// A cut-out of less than this share of the box is "tiny"; of more than
  /// `most`, "the whole box".
  double least = 0.04, most = 0.95;
  /// GrabCut runs on the photo scaled down to this longer side at most.
  int max_side = 900;
};

struct PersonCut {
  cv::Mat mask;         // CV_8UC1 0/255, the photo's size; empty when refused
  std::string problem;  // why it was refused ("" when not)
  int iterations = 0;
  double box_share = 0;  // the mask's area over the box's
  /// Sides of the box on the photo's edge whose strip was taken for
  /// background (0 also when that lost the person and was undone).
  int edge_strips = 0;
};

/// GrabCut in `box` (probable foreground inside, background outside):
/// iterated until stable, the component that touches the box's middle
/// (the centre column, its middle half) kept with its holes filled. Refused
/// (`problem` says why) when the result is tiny, fills the box, or does not
/// touch its middle.
PersonCut CutPerson(const cv::Mat& bgr, cv::Rect box, const CutOptions& options = {});

}  // namespace cmotion
