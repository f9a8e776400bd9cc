// animate's report: what a run was given and what it found, as run.json
// records it, and the warnings a user is to read. Filled by the pipeline
// (AnimateWithReport); what only the caller knows (the paths as given,
// how the photo's person and the reference's masks were found) is filled
// by the caller.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "cmotion/io/cropped_masks.h"
#include "cmotion/pipeline/animate/options.h"
#include "cmotion/pipeline/animate/reference.h"
#include "cmotion/pipeline/animate/result.h"
#include "cmotion/pipeline/animate/sink.h"

namespace cmotion {

struct AnimateReport {
  /// The inputs as the caller named them (run.json's image, mask, bbox,
  /// reference), how the photo's person was found and where the
  /// reference's masks came from (free-form objects; null: not said).
  std::string image, mask, bbox, reference;
  nlohmann::json person, reference_source;
  /// The frames go to a video (the warnings then do not point to run.json's
  /// per-frame figures, which a video's run.json holds too but apart).
  bool to_video = false;

  /// Filled by the pipeline: the options run, what it found (frames and
  /// masks empty), the reference's frame count, the weight its colours had
  /// (0 when it has none), the frames handed to the sink, and the seconds
  /// from the first stage to the last frame.
  AnimateOptions options;
  AnimateResult result;
  int reference_frames = 0;
  double reference_colours = 0;
  int frames = 0;
  double seconds = 0;

  /// Whether the photo's pose is far from every reference frame, or nearer
  /// another frame than the start (eq. 16; false when not measured), and
  /// whether its outline is matched to reference outline of another length
  /// than the heights give (AnimateResult::outline_mismatch over 0.1).
  bool PoseFar() const;
  bool BetterStart() const;
  bool OutlineMismatch() const;

  /// run.json: one object, keys sorted, indented by one space, a newline
  /// at the end.
  std::string ToJson() const;
  /// The warnings known before the first frame (a posture to be held past
  /// a reference's end that is not cyclic), then those of the run's end
  /// (the rest), each one line without the command's prefix, in the order
  /// they are to be read.
  std::vector<std::string> WarningsBeforeFrames() const;
  std::vector<std::string> Warnings() const;
};

/// How AnimateWithReport hands out what it makes: each frame to `sink`,
/// (done, total) after each to `progress` (may be empty), and, before the
/// first frame, the report as far as it is known then to `before_frames`
/// (may be empty; `frames` the frames to come, the frames' checks empty;
/// what it throws ends the run before any frame is made).
struct AnimateCallbacks {
  FrameSink sink;
  std::function<void(int, int)> progress;
  std::function<void(const AnimateReport&)> before_frames;
};

/// AnimateTo (pipeline/animate.h) with its report: the caller fills the
/// report's inputs afterwards.
AnimateReport AnimateWithReport(const cv::Mat& photo, const cv::Mat& photo_mask,
                                const CroppedMasks& reference,
                                const ReferenceImages& reference_images,
                                const AnimateOptions& options, const AnimateCallbacks& callbacks);

/// The names the command line gives the options' choices: "inpaint",
/// "smooth", "transparent", "original" or "#RRGGBB"; "anchored", "own" or
/// "tracked".
std::string BackgroundName(const AnimateOptions& options);
std::string ChainName(ChainMode mode);

}  // namespace cmotion
