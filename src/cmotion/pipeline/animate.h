// animate (the paper's motion extrapolation, §II.B): a still photo of a
// person plus someone else's reference motion (masks) gives the person in
// the photo performing that motion, with their own texture.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "cmotion/core/types.h"
#include "cmotion/io/cropped_masks.h"
#include "cmotion/match/trajectories.h"
#include "cmotion/pipeline/perspective.h"
#include "cmotion/pipeline/self_check.h"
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

/// A motion's cycle: the shift `period` (frames) at which its postures,
/// each centred on its points' mean, come back nearest (`mismatch`: the RMS
/// point distance between frames a period apart, over the RMS distance of
/// the postures from their mean; 0 a perfect repeat), and the points' mean
/// moved per period (`drift`). period 0: none found.
struct MotionCycle {
  int period = 0;
  double mismatch = 1;
  Eigen::Vector2d drift = Eigen::Vector2d::Zero();
};

/// The cycle of `trajectories` (one 2 by n block per frame): the first
/// local minimum of the mean distance between frames P apart, after that
/// distance has risen to half its largest, for 2 <= P <= m - 1 (m frames).
MotionCycle FindCycle(const std::vector<Points2>& trajectories);

/// Seconds spent in each stage.
struct AnimateTimings {
  double contours = 0, correspondence = 0, manifold = 0, mesh = 0, frames = 0;
  /// Parts of `correspondence` and `mesh`: every reference frame's shape
  /// contexts (and its colours along the contour, read as it is described),
  /// and the chaining through them; the photo's triangulation, and the ARAP
  /// factorization.
  double describe = 0, chaining = 0, triangulation = 0, arap_factor = 0;
  /// Waiting for the background (AnimateOptions::background): all of its
  /// time on one thread, what the rest did not hide on more.
  double background = 0;
  /// The frames stage's parts, each summed over the frames (processor
  /// seconds of the threads that made them): the synthesized contour, the ARAP
  /// solve, the texture, the carving (the reference frame carried onto the
  /// frame, and the start's excess), the self-check's figures and the
  /// composite over the background; `sink`: the time the sink took (its
  /// writing), on the thread that hands the frames over.
  double synthesis = 0, arap_solve = 0, texture = 0, carve = 0, check = 0, composite = 0;
  double sink = 0;
};

struct AnimateResult {
  std::vector<cv::Mat> frames;  // CV_8UC4, the photo's size
  std::vector<cv::Mat> masks;   // CV_8UC1 0/255: the person's coverage
  int start = 0;                // the reference frame of output frame 0
  /// Eq. 16 distance of the photo's shape to each reference frame but the
  /// last (filled when the start was chosen automatically, or with
  /// AnimateOptions::pose_check), and the nearest of them.
  std::vector<double> start_distances;
  int nearest_frame = -1;
  /// The share of the photo's outline matched to a part of the reference's
  /// outline of another length than the bodies' heights give
  /// (ShapeSynthesizer::BeyondLeverLimits): 0 on every figure case of
  /// scripts/measure-animate.sh; 0.28-1 on real photos driven by another
  /// pose or view, or by a small reference whose legs merge.
  double outline_mismatch = 0;
  /// Where the sides of the carved gaps lie, pixels beyond the carried
  /// reference silhouette (< 0: inside it; AnimateOptions::carve_width_gain).
  double carve_inner_margin = 0;
  /// The reference's drift in depth as fitted (`applied` when removed).
  PerspectiveTrend perspective;
  /// The first frame in which the person leaves the picture: a tenth more
  /// of the deformed mesh's vertices past its edge (by more than 2 px) than
  /// in the photo itself; -1: never.
  int leaves_picture_at = -1;
  /// Where the photo's top-left corner is in the frames (AnimateOptions::
  /// canvas_fit; (0, 0) when the canvas is the photo's).
  cv::Point canvas_offset{0, 0};
  /// The reference's cycle (found when the output plays past its end), and
  /// whether it was played round again.
  MotionCycle cycle;
  bool looped = false;
  /// The first output frame that holds the last posture of a reference
  /// that is not cyclic; -1: none.
  int held_from = -1;
  /// Per output frame, its silhouette's figures beside those of the
  /// reference frame it follows (pipeline/self_check.h: FindProblems).
  std::vector<FrameCheck> checks;
  AnimateTimings timings;
};

/// Animates the person of `photo` (CV_8UC3/4) with foreground `photo_mask`
/// (CV_8UC1) by the motion of `reference` (masks of one size, frame 0 first),
/// from reference frame `options.start` on. Frame 0 is the person as in the
/// photo; frame t moves the photo's contour with the reference from its
/// start frame to start + t (shape synthesis, synth/shape_synthesis.h), the
/// mesh follows by ARAP and the texture by barycentric transfer from the
/// photo. `reference_images` (empty, or one CV_8UC3/4 frame per mask, of
/// the masks' size): the reference's colours, which join the matching of
/// its frames to one another (CorrespondenceOptions::appearance_weight).
/// `progress` (may be empty) is called after each frame with (done, total).
AnimateResult Animate(const cv::Mat& photo, const cv::Mat& photo_mask,
                      const std::vector<cv::Mat>& reference,
                      const std::vector<cv::Mat>& reference_images, const AnimateOptions& options,
                      const std::function<void(int, int)>& progress = {});

/// The reference's colour frames, each read when its colours are sampled
/// (along its contour, for the matching) and let go: `count` frames (0:
/// none, or one per mask), `frame(i)` frame i (CV_8UC3/4, the masks' size;
/// it may be called from several threads at once).
struct ReferenceImages {
  int count = 0;
  std::function<cv::Mat(int)> frame;
};

/// Frames already in memory as ReferenceImages (they must outlive it).
ReferenceImages HeldImages(const std::vector<cv::Mat>& images);

/// Receives each output frame as it is made: its index (0, 1, … in order),
/// the frame (CV_8UC4) and the person's mask (CV_8UC1 0/255).
using FrameSink = std::function<void(int, const cv::Mat&, const cv::Mat&)>;

/// Animate, each frame handed to `sink` as it is made and not kept
/// (`frames` and `masks` of the result stay empty): memory grows with the
/// frame size, not the number of frames. Frames are made
/// AnimateOptions::threads at a time; the output is the same for any count.
AnimateResult AnimateTo(const cv::Mat& photo, const cv::Mat& photo_mask,
                        const std::vector<cv::Mat>& reference,
                        const std::vector<cv::Mat>& reference_images, const AnimateOptions& options,
                        const FrameSink& sink, const std::function<void(int, int)>& progress = {});

/// AnimateTo with the reference's colour frames read as they are needed
/// and its masks held cropped (each made whole again while it is used):
/// what the run holds of the reference is the person's boxes.
AnimateResult AnimateTo(const cv::Mat& photo, const cv::Mat& photo_mask,
                        const CroppedMasks& reference, const ReferenceImages& reference_images,
                        const AnimateOptions& options, const FrameSink& sink,
                        const std::function<void(int, int)>& progress = {});

/// Trajectories (one 2 by n block per frame, m >= 2) at fractional `times`:
/// on the contour manifold (ContourManifold::PostureAt: linear between its
/// back-projected postures, extended past the ends), or, without
/// `on_manifold`, linear between the frames themselves (extended past the
/// ends along the first and last steps).
std::vector<Points2> ResampleTrajectories(const std::vector<Points2>& trajectories,
                                          const std::vector<double>& times, bool on_manifold);

/// The photo with the person removed: the mask dilated by a few pixels (the
/// person's edge blends into the background) and filled from the rest of
/// the photo by the exemplar fill, or, with `smooth`, by OpenCV's Telea
/// inpainting.
cv::Mat InpaintBackground(const cv::Mat& photo_bgr, const cv::Mat& mask, bool smooth = false);

}  // namespace cmotion
