// Sequences of the procedural figure: a body performing a motion over
// frames, with ground-contact root placement, and their files on disk
// (frame_NNNN.png, mask_NNNN.png, parts_NNNN.png, meta.json).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "cmotion/puppet/body.h"
#include "cmotion/puppet/motion.h"
#include "cmotion/puppet/puppet.h"

namespace cmotion::puppet {

struct SequenceOptions {
  std::string motion = "walk";
  Body body = BodyPreset("adult");
  /// When set: the truth for animate. `body` performs the joint angles and
  /// is translated by this body's root motion scaled by the stature ratio,
  /// anchored at `body`'s own start.
  std::optional<Body> root_from;
  int frames = 40;
  MotionTiming timing;
  RenderOptions render;
  /// Stature of the adult preset in pixels; 0: 0.66 of the canvas height.
  double adult_stature_px = 0;
  /// Ground line (y of the soles at rest); 0: 0.95 of the canvas height.
  double ground_y = 0;
  /// Root x at frame 0; < 0: 0.22 of the width for travelling motions,
  /// the centre otherwise.
  double start_x = -1;

  void Check() const;
  double StaturePx(const Body& b) const;
};

/// A generated sequence: per frame the joint angles and the pose.
struct Sequence {
  MotionSpec motion;
  std::vector<JointAngles> angles;
  std::vector<Pose> poses;
};

/// Poses of `options.body` performing `options.motion` for `options.frames`
/// frames. Deterministic.
Sequence GenerateSequence(const SequenceOptions& options);

/// meta.json of a sequence: format, motion, timing, body proportions,
/// canvas, and per frame the root, the joints and the joint angles.
nlohmann::json SequenceMeta(const Sequence& sequence, const SequenceOptions& options);

/// Checks that `meta` has every field SequenceMeta writes, with the right
/// types and one entry per frame; throws InputError naming `source` and the
/// first problem.
void ValidateSequenceMeta(const nlohmann::json& meta, const std::string& source);

/// Every frame of `options`' sequence rendered in memory: colours as
/// RenderPose gives them (BGR, or BGRA on a transparent background; with
/// `bgr`, always BGR), masks and part labels (RenderPose's `parts`).
struct RenderedSequence {
  std::vector<cv::Mat> images, masks, parts;
};
RenderedSequence RenderSequence(const SequenceOptions& options, bool bgr = false);

/// "parts_0007.png" style names: a frame's part labels (RenderPose's
/// `parts`: 0 background, 1 + Part; docs/usage.md has the table).
std::string PartsName(int index);

/// Renders every frame of `sequence` and writes the frame folder `output`
/// atomically: frame_NNNN.png, mask_NNNN.png, parts_NNNN.png, meta.json.
void WriteSequenceFolder(const Sequence& sequence, const SequenceOptions& options,
                         const std::filesystem::path& output, bool force = false);

}  // namespace cmotion::puppet
