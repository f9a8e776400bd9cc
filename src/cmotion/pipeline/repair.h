// repair (the paper's motion repairing, §III experiment 2, eq. 16): the
// missing frames of a person in a clip, given the good frames either side of
// each gap and a reference motion performed by someone else. The reference
// span whose postures best match the frames around the gap (eq. 16, with
// context frames on each side) is resampled to the gap's length and drives
// the synthesis of the person of the frame before the gap (and, blended
// along the gap, of the frame after it), rendered with that frame's texture.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "cmotion/pipeline/animate.h"

namespace cmotion {

enum class RepairMethod {
  kPaper,   // eq. 16 span search, the span resampled, lever synthesis, ARAP, texture
  kHold,    // the frame before the gap repeated (after it, for a gap at the start)
  kLinear,  // corresponded contours interpolated linearly, textured by the same renderer
  kFlow,    // the whole frames interpolated along dense optical flow (DIS)
  /// After Xu et al. 2008: the reference's frames as templates, rearranged
  /// into the sequence from M_s's nearest to M_e's nearest whose consecutive
  /// shape distances sum least, driving M_s's person.
  kXu2008,
  /// After Ding et al. 2007: silhouettes embedded by LLE, the gap's points
  /// interpolated between M_s's and M_e's, each frame the reference posture
  /// nearest its point, driving M_s's person.
  kDing2007,
};
std::vector<std::string> RepairMethodNames();
/// Throws InputError("--method") for an unknown name.
RepairMethod RepairMethodByName(const std::string& name);
std::string RepairMethodName(RepairMethod method);
/// Whether the method draws on a reference motion (kPaper, kXu2008,
/// kDing2007); kHold, kLinear and kFlow use the frames beside the gap alone.
bool NeedsReference(RepairMethod method);

/// Frames first..last of a clip, inclusive, 0-based.
struct FrameSpan {
  int first = 0;
  int last = 0;
  int length() const { return last - first + 1; }
  bool operator==(const FrameSpan& o) const { return first == o.first && last == o.last; }
};

/// Parses "A-B[,C-D...]" ("A" alone: one frame) for a clip of `frames`
/// frames: sorted, touching ranges joined. Throws InputError("--missing")
/// when it is malformed, a range is reversed, ranges overlap, a frame lies
/// outside 0..frames-1, or every frame would be missing.
std::vector<FrameSpan> ParseMissing(const std::string& text, int frames);

/// ParseMissing's reading of "A-B[,C-D...]" for any flag (`flag` names it
/// in the errors), without the every-frame rule.
std::vector<FrameSpan> ParseFrameRanges(const std::string& flag, const std::string& text,
                                        int frames);

/// A good frame of the clip: its index, colours (CV_8UC3) and the person's
/// mask (CV_8UC1 0/255).
struct ClipFrame {
  int index = 0;
  cv::Mat image;
  cv::Mat mask;
};

/// What repair sees of the clip around one gap.
struct GapContext {
  FrameSpan gap;
  /// Good frames before the gap, nearest first (before[0] is M_s); empty
  /// for a gap at the clip's start.
  std::vector<ClipFrame> before;
  /// Good frames after the gap, nearest first (after[0] is M_e); empty for
  /// a gap at the clip's end.
  std::vector<ClipFrame> after;
  /// The scene behind the person in the repaired frames (CV_8UC3, the
  /// frames' size): for a static camera, the median of the good frames.
  /// Empty: M_s's (or M_e's) frame with its person inpainted.
  cv::Mat background;
};

/// The reference motion, described once for every gap: masks (CV_8UC1, one
/// size), their colour frames (empty, or one CV_8UC3/4 per mask), and each
/// frame's contour shape contexts for eq. 16.
class RepairReference {
 public:
  /// `threads`: for describing the frames (0: every core).
  RepairReference(std::vector<cv::Mat> masks, std::vector<cv::Mat> images, int points,
                  int threads = 0);
  int frames() const { return static_cast<int>(masks_.size()); }
  const std::vector<cv::Mat>& masks() const { return masks_; }
  const std::vector<cv::Mat>& images() const { return images_; }
  /// Frame t's shape contexts, of its mask as it is or mirrored left to right.
  const Eigen::MatrixXd& histograms(int t, bool mirrored = false) const {
    return mirrored ? mirrored_histograms_[t] : histograms_[t];
  }
  /// Each frame's silhouette height, pixels.
  const std::vector<double>& heights() const { return heights_; }

  /// The reference's frames as templates (kXu2008): at most 80, evenly
  /// spread, and their eq. 16 distances to one another; computed once per
  /// orientation, on first use (thread-safe).
  struct Templates {
    std::vector<int> frames;
    std::vector<std::vector<double>> distances;
  };
  const Templates& templates(bool mirrored, int threads = 0) const;

 private:
  std::vector<cv::Mat> masks_, images_;
  std::vector<Eigen::MatrixXd> histograms_, mirrored_histograms_;
  std::vector<double> heights_;
  struct TemplateCache;
  std::shared_ptr<TemplateCache> cache_;
};

struct RepairOptions {
  RepairMethod method = RepairMethod::kPaper;
  int points = 200;
  /// K: good frames on each side of the gap, beyond M_s and M_e, whose
  /// postures join the span search (a bend's way down is then not taken
  /// for its way up).
  int context = 5;
  /// Synthesize forward from M_s and backward from M_e and blend the two
  /// along the gap (shapes by their signed distances, textures cross-faded,
  /// each end's position carried to the other's); off: forward only.
  bool blend = true;
  /// Reference frames per clip frame that a span may play at.
  double min_rate = 0.25, max_rate = 4.0;
  /// Also try the reference mirrored left to right (someone walking the
  /// other way): the orientation whose postures the frames beside the gap
  /// are nearer to (eq. 16) is used.
  bool allow_mirror = true;
  /// The weight of the span search's height term (SpanHeights; 0: eq. 16
  /// alone).
  double height_weight = 1.0;
  /// A cost per octave of a span's rate away from 1 (the reference at the
  /// clip's own pace), beside eq. 16: where the shapes tell spans apart only
  /// weakly (small, noisy silhouettes), a span is not slowed to a standstill.
  double rate_weight = 0.0;
  /// Where the best span's cost lies between these two, the synthesis is
  /// mixed (BlendLayers) with the linear interpolation of the two ends, the
  /// more so the higher the cost, and is linear's alone above the second:
  /// a span that matches poorly (another person's small, noisy silhouettes)
  /// says little about the gap's shapes.
  double linear_mix_from = 0.30, linear_mix_to = 0.40;
  /// A gap whose best span costs more than this (eq. 16, the mean over the
  /// frames matched) is filled by kLinear instead, and the result says so.
  double max_cost = 0.6;
  /// kPaper with a reference whose best span costs more than this: the
  /// person's own motion (the good frames either side of the gap, OwnMotion)
  /// is tried as the reference too, and the cheaper of the two is used
  /// (another person's small, noisy silhouettes seldom follow the gap as
  /// closely as the person's own steps do). Infinity: never.
  double own_motion_from = 0.35;
  /// A run of the person's own good frames needs this many to serve.
  int own_min_frames = 8;
  /// Threads for the span search's shape distances (0: every core); the
  /// result is the same for any count.
  int threads = 0;
  /// The synthesis and rendering (start, times and background are set per
  /// gap).
  AnimateOptions animate;
  void Check() const;
};

/// A reference span: its frames at the gap's two ends (M_s at `start`, M_e
/// at `end`; start < end), the reference frames per clip frame it plays at,
/// and its eq. 16 cost.
struct SpanChoice {
  int start = 0;
  int end = 0;
  double rate = 1;
  double cost = 0;
};

/// The silhouettes' heights (pixels) for the span search's second term:
/// how a candidate span's heights change from frame to frame against how
/// the clip's do (a squat's depth, raised arms), which the shape distance
/// across two bodies tells only weakly.
struct SpanHeights {
  std::vector<double> before, after;  // the context frames', as in FindSpans
  std::vector<double> reference;      // every reference frame's
  /// Its weight against the mean shape distance.
  double weight = 1.0;
};

/// Eq. 16 with context: `before[k][t]` is the shape distance of the k-th
/// good frame before the gap (clip index before_index[k], nearest first) to
/// reference frame t; `after` likewise. Two-sided: every start < end within
/// the rates, each context frame compared with the reference frame at its
/// own time along the span (interpolated), cost the mean. One-sided (one of
/// the two empty): the rate from the context's fit (1 when there is none).
/// With `heights`, each span's cost adds weight × the mean, over the
/// context frames, of |log(h_c / h_0) − log(h_ref(τ_c) / h_ref(τ_0))|, the
/// heights relative to those of the frame nearest the gap (M_s when there
/// is one; M_e is then one of the c); and rate_weight × |log2 rate|. Returns the `keep` best, best
/// first; empty when no span fits.
std::vector<SpanChoice> FindSpans(const std::vector<std::vector<double>>& before,
                                  const std::vector<int>& before_index,
                                  const std::vector<std::vector<double>>& after,
                                  const std::vector<int>& after_index, const FrameSpan& gap,
                                  double min_rate, double max_rate, int keep = 4,
                                  const SpanHeights* heights = nullptr, double rate_weight = 0);

struct GapResult {
  FrameSpan gap;
  int before = -1, after = -1;  // M_s and M_e (-1: none)
  std::string method;           // what filled the gap
  std::string note;             // why it differs from the one asked, if it does
  bool mirrored = false;        // kPaper: the reference was used mirrored
  double linear_mix = 0;        // kPaper: the weight of linear's shapes mixed in
  /// The clip's frames that served as the reference (RepairClip without a
  /// reference); -1: another clip.
  std::pair<int, int> reference_frames{-1, -1};
  std::vector<SpanChoice> spans;  // kPaper: the best spans, best first
  std::vector<int> templates;     // kXu2008, kDing2007: the reference frames used, M_s's first
  std::vector<cv::Mat> frames;    // CV_8UC3, one per gap frame
  std::vector<cv::Mat> masks;     // CV_8UC1 0/255
  double search_seconds = 0, synthesis_seconds = 0;
};

/// Fills one gap. Throws InputError when the gap has no good frame on
/// either side, or the reference has fewer than two frames.
GapResult RepairGap(const GapContext& context, const RepairReference& reference,
                    const RepairOptions& options);
/// The same for a method that needs no reference (NeedsReference false);
/// a CheckError for one that does.
GapResult RepairGap(const GapContext& context, const RepairOptions& options);

/// The person's own good frames either side of a gap, in any order (they
/// are played in the order of their indices): the runs up to the next
/// missing frame (RepairClip gathers at most ClipRepairOptions::self_window
/// on each side).
struct OwnMotion {
  std::vector<ClipFrame> before, after;
};

/// Whether the person's own motion should be tried as this gap's reference:
/// with no reference (`with_reference` null) for a method that needs one,
/// or for the paper's method when the reference's best span costs more than
/// RepairOptions::own_motion_from.
bool WantsOwnMotion(const GapResult* with_reference, const RepairOptions& options);

/// The gap filled with each run of `own` (at least
/// RepairOptions::own_min_frames frames) as the reference; the result whose
/// best span costs least among those and `with_reference` (may be null) is
/// returned, its `reference_frames` naming the run used and its `note` why.
/// Throws InputError("--reference") when there is neither a usable run nor
/// `with_reference`.
GapResult RepairGapWithOwnMotion(const GapContext& context, const OwnMotion& own,
                                 const GapResult* with_reference, const RepairOptions& options);

/// Two RGBA layers (CV_8UC4, straight alpha) blended, `b` weighing `w`: both
/// moved to their weighted mean centroid, the mask the weighted mean of
/// their signed distances, the colours those of the layer weighing more
/// where it covers, else of the other (inpainted where neither does): a
/// cross-fade of two renderings whose limbs lie apart shows both limbs.
cv::Mat BlendLayers(const cv::Mat& a, const cv::Mat& b, double w);

/// Two renderings of the person across a gap blended: `forward[k]` and
/// `backward[k]` (CV_8UC4, straight alpha) for gap frame k, the backward
/// one weighing (k + 1) / (count + 1) (BlendLayers). Returns CV_8UC4
/// layers.
std::vector<cv::Mat> BlendAcrossGap(const std::vector<cv::Mat>& forward,
                                    const std::vector<cv::Mat>& backward);

}  // namespace cmotion
