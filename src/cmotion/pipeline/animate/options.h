// animate's options (pipeline/animate.h): what the run does, each field
// with its default; Check() names a bad one.
#pragma once

#include <vector>

#include <opencv2/core.hpp>

#include "cmotion/match/correspondence.h"
#include "cmotion/match/trajectories.h"
#include "cmotion/pipeline/perspective.h"
#include "cmotion/synth/shape_synthesis.h"

namespace cmotion {

/// kInpaint: the photo with the person removed by the exemplar fill
/// (render/fill.h); kSmooth: by cv::inpaint (Telea), which smears over a
/// large hole but takes a tenth of the time.
enum class BackgroundMode { kInpaint, kSmooth, kTransparent, kOriginal, kColour };

struct AnimateOptions {
  int points = 200;
  BackgroundMode background = BackgroundMode::kInpaint;
  cv::Scalar colour = cv::Scalar(255, 255, 255);  // kColour
  /// Denoise the reference trajectories on the contour manifold before the
  /// synthesis. Off by default: on the figure generator's truth it lowers
  /// the mask IoU, clean and with ±2 px jittered reference masks alike (it
  /// smooths the points' sliding along the contour into cut corners; see
  /// `cmotion measure synthesis` and docs/paper-map.md).
  bool use_manifold = false;
  /// How the reference trajectories are chained (match/trajectories.h).
  ChainMode chain = ChainMode::kAnchored;
  /// Their sliding along the contour smoothed over this many frames
  /// (SmoothAlongContours; 0: off): lowers the texture error
  /// (docs/paper-map.md).
  double trajectory_smoothing = 1.0;
  int supersample = 2;
  ShapeSynthesisOptions synthesis;
  /// Cut the moved photo where the reference silhouette, carried into the
  /// frame by a TPS on the contour partners, shows background farther than
  /// `carve_margin` pixels from it (the photo's touching legs parting).
  /// The gaps cut between parts follow the two bodies' widths: each side of
  /// a gap moves by carve_width_gain times how much wider each side of the
  /// photo's limbs is than the reference's (SideWidthDifference, CarveKeep
  /// in pipeline/carve.h): a slimmer photo gets wider gaps (a stouter one
  /// the reference's, not narrower: that closes narrow gaps).
  bool carve = true;
  /// Only what the reference leaves out after its start frame is cut: the
  /// parts of the photo its start frame already leaves out (a stouter
  /// body, arms held otherwise, background in the photo's mask) are carried
  /// along uncut, so that frame 1 continues the photo.
  bool carve_from_start = true;
  /// A cut that parts the person into more pieces than the reference frame
  /// has is undone (KeepInOnePiece): a limb posed otherwise than the
  /// reference's is not severed where the reference shows background.
  bool carve_in_one_piece = true;
  /// The render's holes that the carried reference covers are filled, their
  /// colours inpainted from the person around them (HolesTheReferenceCovers).
  bool carve_fill_holes = true;
  int carve_margin = 2;
  double carve_width_gain = 1.5;
  /// Draw the deformed mesh on the frames (white; the contour in red). The
  /// masks are not affected.
  bool mesh_overlay = false;
  /// The reference frame whose pose the photo matches; the motion plays from
  /// it to the last frame. -1: the frame most like the photo by the shape
  /// distance of eq. 16.
  int start = 0;
  /// Weight of the reference frames' colours in the matching of one frame
  /// to another (0: their masks alone; docs/paper-map.md).
  double reference_colour_weight = CorrespondenceOptions{}.appearance_weight;
  /// Remove the reference's drift in depth (a walker coming towards or
  /// going away from the camera grows or shrinks and moves down or up the
  /// image) before the synthesis, when the person's height changes steadily
  /// by `perspective_options.min_change` or more and their feet move with
  /// it (pipeline/perspective.h).
  bool perspective = true;
  PerspectiveOptions perspective_options;
  /// The reference times the output frames play, in reference frames after
  /// `start` (fractional; times[0] must be 0): output frame k shows the
  /// motion from the start to start + times[k]. Empty: every reference
  /// frame from the start on. The trajectories are resampled at these times
  /// (ResampleTrajectories), past either end extended along the motion of
  /// the end frames.
  std::vector<double> times;
  /// Without `times`: the motion played `speed` times as fast as the
  /// reference (0.5: half speed, every other output frame between two of
  /// its frames), for `frames` output frames (0: as many as the reference
  /// has from the start at that speed; more: extended past its end along
  /// its last step).
  double speed = 1.0;
  int frames = 0;
  /// Past the reference's end, a cyclic reference (FindCycle: its postures
  /// come back within `cycle_tolerance`) is played round again, its root's
  /// travel per cycle carried on, and any other holds its last posture;
  /// off: extended along the last step (ResampleTrajectories).
  bool loop = true;
  double cycle_tolerance = 0.3;
  /// How much of the reference's travel (its root's horizontal motion) the
  /// person follows: 1 as the reference (scaled by the height ratio), 0 in
  /// place, 0.5 half as far. Its vertical motion (a squat's hips going
  /// down, a jump) is kept whatever the travel.
  double travel = 1.0;
  /// Grow the canvas so that every frame holds the whole person: the photo
  /// padded on the sides the motion goes past (its background mirrored out
  /// to the new edges); AnimateResult::canvas_offset says where the photo's
  /// corner is.
  bool canvas_fit = false;
  /// When set (a CV_8UC3 image of the photo's size): the frames are
  /// composited over it, whatever `background` says.
  cv::Mat background_image;
  /// Resample on the contour manifold (its back-projected postures) rather
  /// than linearly between the trajectories' own frames.
  bool resample_on_manifold = false;
  /// Threads making the output frames (0: every core); the frames are the
  /// same for any count.
  int threads = 0;
  /// Measure the photo's shape against every reference frame (eq. 16) even
  /// when the start is given, so that a pose the reference never takes can
  /// be warned of (AnimateResult::start_distances).
  bool pose_check = true;
  void Check() const;
};

}  // namespace cmotion
