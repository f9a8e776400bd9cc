// The reference motion a user gives `animate` and `repair`: a folder of
// masks (with or without their frames), or a video file or a folder of
// frames without masks, from which the person is extracted and tracked
// first (pipeline/video_person.h, as `cmotion silhouettes` does).
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "cmotion/segment/silhouettes.h"

namespace cmotion {

struct ReferenceFlags {
  std::string range;                  // --reference-range A-B
  std::string track;                  // --track X,Y
  int track_id = -1;                  // --track-id N
  std::string segmentation = "vibe";  // --segmentation (the best measured)
  std::string plate;                  // --reference-background FILE
};

/// A clean plate for `method` (median or ViBe; InputError naming `flag`
/// otherwise, or when it is not of the frames' `size`), as CV_8UC3.
cv::Mat ReadPlate(const std::string& path, const std::string& flag, BackgroundMethod method,
                  cv::Size size);

/// Adds --reference-range, --track, --track-id, --segmentation and
/// --reference-background.
void AddReferenceFlags(CLI::App& app, ReferenceFlags* flags);

struct ReferenceMotion {
  std::vector<cv::Mat> masks;   // CV_8UC1 0/255, one size
  std::vector<cv::Mat> images;  // CV_8UC3, one per mask, or none
  /// For run.json: where the masks came from ("masks" or "extracted"),
  /// and for an extracted person the track, why it was chosen, the frames
  /// used and its flaws in the range.
  nlohmann::json info;
};

/// Reads `path`. A folder holding mask_NNNN.png is read as it is (the
/// video flags are then refused); a video file or a folder of frames
/// alone has its person extracted. `with_images`: keep the colour frames.
/// Throws InputError naming the input or the flag at fault.
ReferenceMotion LoadReference(const std::string& path, const ReferenceFlags& flags,
                              bool with_images, bool quiet);

}  // namespace cmotion
