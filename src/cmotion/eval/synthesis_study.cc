#include "cmotion/eval/synthesis_study.h"

#include <algorithm>

#include "cmotion/contour/contour.h"
#include "cmotion/core/check.h"
#include "cmotion/eval/metrics.h"
#include "cmotion/eval/noise.h"
#include "cmotion/manifold/contour_manifold.h"
#include "cmotion/match/correspondence.h"
#include "cmotion/match/trajectories.h"
#include "cmotion/puppet/sequence.h"

namespace cmotion {
namespace {

std::vector<cv::Mat> Masks(const puppet::Sequence& seq, const puppet::SequenceOptions& o,
                           std::vector<cv::Mat>* images = nullptr) {
  std::vector<cv::Mat> masks(seq.poses.size());
  if (images != nullptr) images->resize(seq.poses.size());
  for (std::size_t t = 0; t < seq.poses.size(); ++t) {
    puppet::RenderPose(seq.poses[t], o.render, images != nullptr ? &(*images)[t] : nullptr,
                       &masks[t]);
  }
  return masks;
}

}  // namespace

std::vector<SynthesisStudyRow> RunSynthesisStudy(const SynthesisStudyOptions& options) {
  CMOTION_CHECK(options.frames >= 2) << "SynthesisStudyOptions.frames";
  ContourOptions co;
  co.points = options.points;
  std::vector<SynthesisStudyRow> rows;
  for (const std::string& motion : puppet::MotionNames()) {
    // The reference, as animate sees it (measure-animate.sh's cases).
    puppet::SequenceOptions ro;
    ro.motion = motion;
    ro.frames = options.frames;
    ro.timing.travel = 0.5;
    ro.render.background = puppet::Background::kPlain;
    const puppet::Sequence ref = puppet::GenerateSequence(ro);
    std::vector<cv::Mat> ref_images;
    const std::vector<cv::Mat> ref_masks = Masks(ref, ro, &ref_images);
    std::vector<Contour> m;
    std::vector<DescribedContour> described;
    CorrespondenceOptions chaining = TrajectoryCorrespondenceOptions();
    chaining.appearance_weight = options.reference_colour_weight;
    for (std::size_t t = 0; t < ref_masks.size(); ++t) {
      m.push_back(ExtractContour(
          JitterMaskBoundary(ref_masks[t], options.jitter, static_cast<unsigned>(7 * t + 1)), co));
      described.push_back(Describe(m.back(), chaining));
      if (chaining.appearance_weight > 0) {
        described.back().appearance = ContourAppearance(m.back(), ref_images[t]);
      }
    }
    std::vector<Points2> estimated = ChainTrajectories(described, chaining, ChainMode::kAnchored);
    if (options.use_manifold) estimated = ContourManifold(estimated, {}).back_projected();
    SmoothAlongContours(&estimated, m, options.trajectory_smoothing);
    const int n_ref = static_cast<int>(m[0].cols());
    std::vector<Points2> true_paths(options.frames, Points2(2, n_ref));
    for (int i = 0; i < n_ref; ++i) {
      const puppet::Material mat = ref.poses[0].MaterialOnBoundary(m[0].col(i));
      for (int t = 0; t < options.frames; ++t) true_paths[t].col(i) = ref.poses[t].PointOf(mat);
    }
    // The material under each estimated point at every frame (the same for
    // every object body): the ideal transfer carries it onto the body.
    std::vector<std::vector<puppet::Material>> material_at(options.frames);
    for (int t = 0; t < options.frames; ++t) {
      for (int j = 0; j < n_ref; ++j) {
        material_at[t].push_back(ref.poses[t].MaterialOnBoundary(estimated[t].col(j)));
      }
    }
    const std::vector<Eigen::Vector2d> root = TrackRoot(estimated),
                                       true_root = TrackRoot(true_paths);
    const Eigen::VectorXd arc0 = ArcLengths(m[0]);
    const double perimeter0 = Perimeter(m[0]);

    for (const std::string& body : puppet::BodyPresetNames()) {
      puppet::SequenceOptions oo = ro;
      oo.body = puppet::BodyPreset(body);
      if (body != "adult") oo.root_from = puppet::BodyPreset("adult");
      const puppet::Sequence obj = body == "adult" ? ref : puppet::GenerateSequence(oo);
      const std::vector<cv::Mat> truth = body == "adult" ? ref_masks : Masks(obj, oo);
      puppet::SequenceOptions own_options = ro;
      own_options.body = oo.body;
      const std::vector<cv::Mat> own_truth =
          body == "adult" ? ref_masks : Masks(puppet::GenerateSequence(own_options), own_options);
      const Contour s1 = ExtractContour(truth[0], co);
      // Partners: animate's (eq. 1–4 and the final stage onto M_0) and the
      // truth (S_1's material on the adult at frame 0, on M_0's contour).
      const Eigen::VectorXd partner = Correspond(s1, m[0]).target_arc / perimeter0 * n_ref;
      Eigen::VectorXd true_partner(s1.cols());
      for (Eigen::Index i = 0; i < s1.cols(); ++i) {
        const puppet::Material mat = obj.poses[0].MaterialOnBoundary(s1.col(i));
        true_partner(i) =
            ProjectToPolygon(m[0], arc0, ref.poses[0].PointOf(mat), 0, n_ref) / perimeter0 * n_ref;
      }
      const double ratio = ContourHeight(s1) / std::max(1.0, ContourHeight(m[0]));
      const ShapeSynthesizer est(s1, partner, n_ref, ratio, options.synthesis);
      const ShapeSynthesizer tru(s1, true_partner, n_ref, ratio, options.synthesis);
      SynthesisStudyRow row;
      row.motion = motion;
      row.body = body;
      const cv::Size size = truth[0].size();
      auto iou = [&](const Points2& s, int t) {
        return CompareMasks(RasterizeContour(s, size), truth[t]).iou;
      };
      for (int t = 1; t < options.frames; ++t) {
        const Eigen::Vector2d shift = root[t] - root[0];
        const Points2 synthesized = est.Synthesize(estimated[0], estimated[t], shift);
        const double e = iou(synthesized, t);
        row.estimated += e;
        row.own_motion += CompareMasks(RasterizeContour(synthesized, size), own_truth[t]).iou;
        row.worst = std::min(row.worst, e);
        row.true_partners += iou(tru.Synthesize(estimated[0], estimated[t], shift), t);
        row.true_paths +=
            iou(est.Synthesize(true_paths[0], true_paths[t], true_root[t] - true_root[0]), t);
        // The reference's outline points at t carried onto the object body
        // by their material at t: the outline any transfer of those points
        // would ideally give.
        Points2 carried(2, n_ref);
        for (int j = 0; j < n_ref; ++j) carried.col(j) = obj.poses[t].PointOf(material_at[t][j]);
        row.true_map += iou(est.PartnerPoints(carried), t);
      }
      row.estimated /= options.frames - 1;
      row.own_motion /= options.frames - 1;
      row.true_partners /= options.frames - 1;
      row.true_paths /= options.frames - 1;
      row.true_map /= options.frames - 1;
      rows.push_back(row);
    }
  }
  return rows;
}

}  // namespace cmotion
