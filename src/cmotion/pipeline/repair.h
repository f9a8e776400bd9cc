// repair (the paper's motion repairing, §III experiment 2, eq. 16): the
// missing frames of a person in a clip, given the good frames either side of
// each gap and a reference motion performed by someone else. The reference
// span whose postures best match the frames around the gap (eq. 16, with
// context frames on each side) is resampled to the gap's length and drives
// the synthesis of the person of the frame before the gap (and, blended
// along the gap, of the frame after it), rendered with that frame's texture.
#pragma once

#include <string>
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
};
std::vector<std::string> RepairMethodNames();
/// Throws InputError("--method") for an unknown name.
RepairMethod RepairMethodByName(const std::string& name);
std::string RepairMethodName(RepairMethod method);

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
  RepairReference(std::vector<cv::Mat> masks, std::vector<cv::Mat> images, int points);
  int frames() const { return static_cast<int>(masks_.size()); }
  const std::vector<cv::Mat>& masks() const { return masks_; }
  const std::vector<cv::Mat>& images() const { return images_; }
  const Eigen::MatrixXd& histograms(int t) const { return histograms_[t]; }

 private:
  std::vector<cv::Mat> masks_, images_;
  std::vector<Eigen::MatrixXd> histograms_;
};

struct RepairOptions {
  RepairMethod method = RepairMethod::kPaper;
  int points = 200;
  /// K: good frames on each side of the gap, beyond M_s and M_e, whose
  /// postures join the span search (a bend's way down is then not taken
  /// for its way up).
  int context = 2;
  /// Synthesize forward from M_s and backward from M_e and blend the two
  /// along the gap (shapes by their signed distances, textures cross-faded,
  /// each end's position carried to the other's); off: forward only.
  bool blend = true;
  /// Reference frames per clip frame that a span may play at.
  double min_rate = 0.25, max_rate = 4.0;
  /// A gap whose best span costs more than this (eq. 16, the mean over the
  /// frames matched) is filled by kLinear instead, and the result says so.
  double max_cost = 0.6;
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

/// Eq. 16 with context: `before[k][t]` is the shape distance of the k-th
/// good frame before the gap (clip index before_index[k], nearest first) to
/// reference frame t; `after` likewise. Two-sided: every start < end within
/// the rates, each context frame compared with the reference frame at its
/// own time along the span (interpolated), cost the mean. One-sided (one of
/// the two empty): the rate from the context's fit (1 when there is none).
/// Returns the `keep` best, best first; empty when no span fits.
std::vector<SpanChoice> FindSpans(const std::vector<std::vector<double>>& before,
                                  const std::vector<int>& before_index,
                                  const std::vector<std::vector<double>>& after,
                                  const std::vector<int>& after_index, const FrameSpan& gap,
                                  double min_rate, double max_rate, int keep = 4);

struct GapResult {
  FrameSpan gap;
  int before = -1, after = -1;  // M_s and M_e (-1: none)
  std::string method;           // what filled the gap
  std::string note;             // why it differs from the one asked, if it does
  std::vector<SpanChoice> spans;  // kPaper: the best spans, best first
  std::vector<cv::Mat> frames;    // CV_8UC3, one per gap frame
  std::vector<cv::Mat> masks;     // CV_8UC1 0/255
  double search_seconds = 0, synthesis_seconds = 0;
};

/// Fills one gap. Throws InputError when the gap has no good frame on
/// either side, or the reference has fewer than two frames.
GapResult RepairGap(const GapContext& context, const RepairReference& reference,
                    const RepairOptions& options);

/// Two renderings of the person across a gap blended: `forward[k]` and
/// `backward[k]` (CV_8UC4, straight alpha) for gap frame k, the backward
/// one weighing (k + 1) / (count + 1). Masks by the weighted mean of their
/// signed distances; colours cross-faded where both cover, else taken from
/// the one that does. Returns CV_8UC4 layers.
std::vector<cv::Mat> BlendAcrossGap(const std::vector<cv::Mat>& forward,
                                    const std::vector<cv::Mat>& backward);

}  // namespace cmotion
