#include "cmotion/eval/synthesis_study.h"

#include <algorithm>

#include "cmotion/contour/contour.h"
#include "cmotion/core/check.h"
#include "cmotion/eval/metrics.h"
#include "cmotion/eval/noise.h"
#include "cmotion/manifold/contour_manifold.h"
#include "cmotion/match/correspondence.h"
#include "cmotion/match/trajectories.h"
#include "cmotion/pipeline/animate.h"
#include "cmotion/puppet/sequence.h"

namespace cmotion {
namespace {

// A sequence's frames as RenderPose draws them, with the truth's part
// groups (puppet::PartGroupLabels).
struct Frames {
  std::vector<cv::Mat> images, masks, groups;
};

Frames Render(const puppet::Sequence& seq, const puppet::SequenceOptions& o) {
  Frames f;
  f.images.resize(seq.poses.size());
  f.masks.resize(seq.poses.size());
  f.groups.resize(seq.poses.size());
  cv::Mat parts;
  for (std::size_t t = 0; t < seq.poses.size(); ++t) {
    puppet::RenderPose(seq.poses[t], o.render, &f.images[t], &f.masks[t], &parts);
    f.groups[t] = puppet::PartGroupLabels(parts);
  }
  return f;
}

// One motion's reference as animate sees it (measure-animate.sh's cases),
// its trajectories estimated and true.
struct Reference {
  puppet::SequenceOptions options;
  puppet::Sequence sequence;
  Frames frames;
  std::vector<cv::Mat> seen_masks;  // with the study's boundary jitter
  std::vector<Contour> contours;    // M_t
  std::vector<Points2> estimated;   // animate's trajectories
  std::vector<Points2> true_paths;  // frame 0's material followed
  /// The material under each estimated point at every frame (the same for
  /// every object body): the ideal transfer carries it onto the body.
  std::vector<std::vector<puppet::Material>> material_at;
  std::vector<Eigen::Vector2d> root, true_root;
  Eigen::VectorXd arc0;
  double perimeter0 = 0;
  int n = 0;
};

// Animate's trajectories through the reference's contours (chained, on the
// manifold if asked, their sliding smoothed).
void EstimateTrajectories(const SynthesisStudyOptions& options, const ContourOptions& co,
                          Reference* ref) {
  CorrespondenceOptions chaining = TrajectoryCorrespondenceOptions();
  chaining.appearance_weight = options.reference_colour_weight;
  std::vector<DescribedContour> described;
  for (std::size_t t = 0; t < ref->frames.masks.size(); ++t) {
    ref->seen_masks.push_back(
        JitterMaskBoundary(ref->frames.masks[t], options.jitter, static_cast<unsigned>(7 * t + 1)));
    ref->contours.push_back(ExtractContour(ref->seen_masks.back(), co));
    described.push_back(Describe(ref->contours.back(), chaining));
    if (chaining.appearance_weight > 0) {
      described.back().appearance = ContourAppearance(ref->contours.back(), ref->frames.images[t]);
    }
  }
  ref->estimated = ChainTrajectories(described, chaining, ChainMode::kAnchored);
  if (options.use_manifold) ref->estimated = ContourManifold(ref->estimated, {}).back_projected();
  SmoothAlongContours(&ref->estimated, ref->contours, options.trajectory_smoothing);
}

// The truth's side: frame 0's outline material followed through the
// motion, and the material under each estimated point.
void FollowMaterial(int frames, Reference* ref) {
  const std::vector<Contour>& m = ref->contours;
  ref->n = static_cast<int>(m[0].cols());
  ref->true_paths.assign(frames, Points2(2, ref->n));
  for (int i = 0; i < ref->n; ++i) {
    const puppet::Material mat = ref->sequence.poses[0].MaterialOnBoundary(m[0].col(i));
    for (int t = 0; t < frames; ++t)
      ref->true_paths[t].col(i) = ref->sequence.poses[t].PointOf(mat);
  }
  ref->material_at.assign(frames, {});
  for (int t = 0; t < frames; ++t) {
    for (int j = 0; j < ref->n; ++j) {
      ref->material_at[t].push_back(
          ref->sequence.poses[t].MaterialOnBoundary(ref->estimated[t].col(j)));
    }
  }
  ref->root = TrackRoot(ref->estimated);
  ref->true_root = TrackRoot(ref->true_paths);
  ref->arc0 = ArcLengths(m[0]);
  ref->perimeter0 = Perimeter(m[0]);
}

Reference DescribeReference(const std::string& motion, const SynthesisStudyOptions& options,
                            const ContourOptions& co) {
  Reference ref;
  ref.options.motion = motion;
  ref.options.frames = options.frames;
  ref.options.timing.travel = 0.5;
  ref.options.render.background = puppet::Background::kPlain;
  ref.sequence = puppet::GenerateSequence(ref.options);
  ref.frames = Render(ref.sequence, ref.options);
  EstimateTrajectories(options, co, &ref);
  FollowMaterial(options.frames, &ref);
  return ref;
}

// An object body performing the reference's motion: the truth (moved by
// the adult's root motion scaled by the height ratio) and the masks of its
// own grounded motion. The adult is the reference itself.
struct ObjectBody {
  puppet::Sequence sequence;
  Frames truth;
  std::vector<cv::Mat> own_masks;
};

ObjectBody RenderObject(const Reference& ref, const std::string& body) {
  if (body == "adult") return {ref.sequence, ref.frames, ref.frames.masks};
  puppet::SequenceOptions oo = ref.options;
  oo.body = puppet::BodyPreset(body);
  oo.root_from = puppet::BodyPreset("adult");
  ObjectBody obj;
  obj.sequence = puppet::GenerateSequence(oo);
  obj.truth = Render(obj.sequence, oo);
  puppet::SequenceOptions own_options = ref.options;
  own_options.body = oo.body;
  obj.own_masks = Render(puppet::GenerateSequence(own_options), own_options).masks;
  return obj;
}

// The truth's partners of S_1 on M_0: S_1's material on the adult at frame
// 0, projected onto M_0's contour, as sample indices.
Eigen::VectorXd TruePartners(const Contour& s1, const Reference& ref, const ObjectBody& obj) {
  Eigen::VectorXd partner(s1.cols());
  for (Eigen::Index i = 0; i < s1.cols(); ++i) {
    const puppet::Material mat = obj.sequence.poses[0].MaterialOnBoundary(s1.col(i));
    partner(i) =
        ProjectToPolygon(ref.contours[0], ref.arc0, ref.sequence.poses[0].PointOf(mat), 0, ref.n) /
        ref.perimeter0 * ref.n;
  }
  return partner;
}

// The reference's outline points at t carried onto the object body by
// their material at t: the outline any transfer of those points would
// ideally give.
Points2 CarriedOutline(const Reference& ref, const ObjectBody& obj, int t) {
  Points2 carried(2, ref.n);
  for (int j = 0; j < ref.n; ++j)
    carried.col(j) = obj.sequence.poses[t].PointOf(ref.material_at[t][j]);
  return carried;
}

// The filled shapes S_t of one case scored against the truth's masks (and,
// when `parts` is set, their cover of each part).
SynthesisStudyRow ScoreShapes(const Reference& ref, const ObjectBody& obj,
                              const SynthesisStudyOptions& options, const ContourOptions& co,
                              SynthesisPartCounts* parts) {
  const std::vector<cv::Mat>& truth = obj.truth.masks;
  const Contour s1 = ExtractContour(truth[0], co);
  // Partners: animate's (eq. 1–4 and the final stage onto M_0) and the truth.
  const Eigen::VectorXd partner =
      Correspond(s1, ref.contours[0]).target_arc / ref.perimeter0 * ref.n;
  const double ratio = ContourHeight(s1) / std::max(1.0, ContourHeight(ref.contours[0]));
  const ShapeSynthesizer est(s1, partner, ref.n, ratio, options.synthesis);
  const ShapeSynthesizer tru(s1, TruePartners(s1, ref, obj), ref.n, ratio, options.synthesis);
  const cv::Size size = truth[0].size();
  SynthesisStudyRow row;
  for (int t = 1; t < options.frames; ++t) {
    const Eigen::Vector2d shift = ref.root[t] - ref.root[0];
    const Eigen::Vector2d true_shift = ref.true_root[t] - ref.true_root[0];
    const cv::Mat shapes[4] = {
        RasterizeContour(est.Synthesize(ref.estimated[0], ref.estimated[t], shift), size),
        RasterizeContour(tru.Synthesize(ref.estimated[0], ref.estimated[t], shift), size),
        RasterizeContour(est.Synthesize(ref.true_paths[0], ref.true_paths[t], true_shift), size),
        RasterizeContour(est.PartnerPoints(CarriedOutline(ref, obj, t)), size)};
    const double e = CompareMasks(shapes[0], truth[t]).iou;
    row.estimated += e;
    row.own_motion += CompareMasks(shapes[0], obj.own_masks[t]).iou;
    row.worst = std::min(row.worst, e);
    row.true_partners += CompareMasks(shapes[1], truth[t]).iou;
    row.true_paths += CompareMasks(shapes[2], truth[t]).iou;
    row.true_map += CompareMasks(shapes[3], truth[t]).iou;
    if (parts == nullptr) continue;
    std::vector<PartCounts>* sums[4] = {&parts->estimated, &parts->true_partners,
                                        &parts->true_paths, &parts->true_map};
    for (int k = 0; k < 4; ++k) {
      AddPartCounts(CountPartsCovered(shapes[k], obj.truth.groups[t], puppet::kPartGroupCount),
                    sums[k]);
    }
  }
  for (double* mean :
       {&row.estimated, &row.own_motion, &row.true_partners, &row.true_paths, &row.true_map}) {
    *mean /= options.frames - 1;
  }
  return row;
}

// The whole of animate on one case (from reference frame 0, as the truth
// moves) and the photo held still, scored per part.
void ScoreAnimateParts(const Reference& ref, const ObjectBody& obj,
                       const SynthesisStudyOptions& options, SynthesisPartCounts* parts) {
  AnimateOptions ao;
  ao.points = options.points;
  ao.start = 0;
  ao.frames = options.frames;
  ao.use_manifold = options.use_manifold;
  ao.synthesis = options.synthesis;
  ao.reference_colour_weight = options.reference_colour_weight;
  ao.trajectory_smoothing = options.trajectory_smoothing;
  const Frames& truth = obj.truth;
  const AnimateResult result =
      Animate(truth.images[0], truth.masks[0], ref.seen_masks, ref.frames.images, ao);
  CMOTION_CHECK(static_cast<int>(result.frames.size()) == options.frames)
      << "animate made " << result.frames.size() << " frames";
  const int groups = puppet::kPartGroupCount;
  for (int t = 1; t < options.frames; ++t) {
    AddPartCounts(CountPartsDrawn(result.frames[t], result.masks[t], truth.images[t],
                                  truth.groups[t], groups, options.part_scores),
                  &parts->animate);
    AddPartCounts(CountPartsDrawn(truth.images[0], truth.masks[0], truth.images[t], truth.groups[t],
                                  groups, options.part_scores),
                  &parts->held);
  }
}

}  // namespace

std::vector<SynthesisStudyRow> RunSynthesisStudy(const SynthesisStudyOptions& options) {
  CMOTION_CHECK(options.frames >= 2) << "SynthesisStudyOptions.frames";
  ContourOptions co;
  co.points = options.points;
  std::vector<SynthesisStudyRow> rows;
  for (const std::string& motion : puppet::MotionNames()) {
    const Reference ref = DescribeReference(motion, options, co);
    for (const std::string& body : puppet::BodyPresetNames()) {
      const ObjectBody obj = RenderObject(ref, body);
      SynthesisPartCounts parts;
      SynthesisStudyRow row =
          ScoreShapes(ref, obj, options, co, options.score_parts ? &parts : nullptr);
      if (options.score_parts) ScoreAnimateParts(ref, obj, options, &parts);
      row.motion = motion;
      row.body = body;
      row.parts = std::move(parts);
      rows.push_back(std::move(row));
    }
  }
  return rows;
}

}  // namespace cmotion
