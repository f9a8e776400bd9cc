// The contour-manifold measurement on the figure generator's truth:
// back-projection error of true trajectories against k for each feature map,
// and denoising of trajectories taken from damaged silhouettes.
#pragma once

#include <string>
#include <vector>

#include "cmotion/manifold/contour_manifold.h"

namespace cmotion {

struct ManifoldStudyOptions {
  int points = 200;
  int frames = 24;
  std::vector<int> dims = {1, 2, 3, 4, 6, 8, 10, 12};
  /// The window map's options (feature, back-projection and dims are set
  /// per row); the truncated rows use `truncated_pca_tolerance`.
  ContourManifoldOptions manifold;
  double truncated_pca_tolerance = 1e-2;
  double jitter = 2.0;     // boundary jitter of the damaged masks, ±px
  int damaged_frames = 3;  // frames whose arm is cut short or thickened
  unsigned seed = 1;
};

struct ManifoldStudyRow {
  std::string motion;
  /// "literal" and "window" (truncated at k), "default" (the window map,
  /// shrunk and robust; k is not used for its back-projection).
  std::string model;
  int dims = 0;
  int outliers = 0;         // observations replaced by the robust re-projection (default)
  double clean_rms = 0;     // back-projection of clean trajectories vs truth, px
  double noisy_rms = 0;     // damaged trajectories vs clean truth, px (before)
  double denoised_rms = 0;  // back-projection of damaged ones vs clean truth (after)
};

/// For each motion (adult body): the literal and truncated window maps for
/// every k, and the default model.
std::vector<ManifoldStudyRow> RunManifoldStudy(const ManifoldStudyOptions& options);

/// The clean and damaged trajectories of one motion used by the study:
/// clean, frame 0's contour points followed by their material through the
/// frames; damaged, the same plus, in every frame, how far the damage moves
/// each point's projection onto the contour (damaged contour minus clean).
void StudyTrajectories(const std::string& motion, const ManifoldStudyOptions& options,
                       std::vector<Points2>* clean, std::vector<Points2>* damaged);

}  // namespace cmotion
