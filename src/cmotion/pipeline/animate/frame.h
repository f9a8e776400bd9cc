// animate's frame: one output frame made from the stages' outputs, each of
// its parts timed: synthesis (S_t), the ARAP solve, the texture, the
// carving and its holes, the self-check's figures, the composite.
#pragma once

#include <vector>

#include <opencv2/core.hpp>

#include "cmotion/pipeline/animate/carving.h"
#include "cmotion/pipeline/animate/composite.h"
#include "cmotion/pipeline/animate/mesh.h"
#include "cmotion/pipeline/animate/options.h"
#include "cmotion/pipeline/animate/photo.h"
#include "cmotion/pipeline/animate/synthesis.h"
#include "cmotion/pipeline/animate/timing.h"
#include "cmotion/pipeline/self_check.h"

namespace cmotion {

/// What every frame is made from (read only, shared by the threads).
struct FrameInputs {
  const AnimateOptions& options;
  const PreparedPhoto& photo;
  const PhotoOnReference& match;
  const Timeline& timeline;
  const PhotoMesh& mesh;
  const Carver& carver;
  const Backdrop& backdrop;
  /// The self-check's figures of each reference frame from the start on.
  const std::vector<SilhouetteFigures>& reference_figures;
};

/// Processor seconds of each part of a frame (AnimateTimings).
struct FrameSeconds {
  double synthesis = 0, arap_solve = 0, texture = 0, carve = 0, check = 0, composite = 0;
};

/// One output frame.
struct MadeFrame {
  cv::Mat frame;       // CV_8UC4
  cv::Mat mask;        // CV_8UC1 0/255: the person's coverage
  double outside = 0;  // the share of mesh vertices outside the picture
  FrameCheck check;
  FrameSeconds seconds;
};

/// Output frame `t`.
MadeFrame MakeFrame(const FrameInputs& in, int t);

}  // namespace cmotion
