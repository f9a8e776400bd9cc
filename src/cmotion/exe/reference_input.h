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

#include "cmotion/io/frame_folder.h"
#include "cmotion/pipeline/animate.h"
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
  CroppedMasks masks;           // CV_8UC1 0/255, one size
  std::vector<cv::Mat> images;  // CV_8UC3, one per mask, or none
  /// ColourFrames::kLater from a folder: the colour frames' files, read
  /// when needed (`images` then empty).
  std::vector<std::filesystem::path> image_files;
  /// The colour frames as AnimateTo reads them (held or read from their
  /// files; none when there are neither); valid while this lives.
  ReferenceImages Images() const;
  /// For run.json: where the masks came from ("masks" or "extracted"),
  /// and for an extracted person the track, why it was chosen, the frames
  /// used and its flaws in the range.
  nlohmann::json info;
};

/// Reads `path`. A folder holding mask_NNNN.png is read as it is (the
/// video flags are then refused); a video file or a folder of frames
/// alone has its person extracted. `colours`: the colour frames kept
/// (kNow), or from a folder of masks and frames named to be read later
/// (kLater); a folder is read on up to ThreadCount(threads) threads.
/// Throws InputError naming the input or the flag at fault.
ReferenceMotion LoadReference(const std::string& path, const ReferenceFlags& flags,
                              ColourFrames colours, bool quiet, int threads = 0);

}  // namespace cmotion
