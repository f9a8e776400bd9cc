#include "cmotion/eval/correspondence_study.h"

#include <algorithm>
#include <cmath>
#include <random>

#include <opencv2/imgproc.hpp>

#include "cmotion/eval/correspondence_truth.h"
#include "cmotion/eval/noise.h"
#include "cmotion/match/trajectories.h"
#include "cmotion/puppet/sequence.h"

namespace cmotion {
namespace {

struct Frame {
  puppet::Pose pose;
  Contour contour;
  DescribedContour described;  // with the frame's colours when the study weighs them
};

Frame MakeFrame(const puppet::Sequence& seq, const puppet::SequenceOptions& o, int t,
                const CorrespondenceStudyOptions& study, unsigned salt) {
  const bool colours = study.correspondence.appearance_weight > 0;
  cv::Mat image, mask;
  puppet::RenderPose(seq.poses[t], o.render, colours ? &image : nullptr, &mask);
  mask = JitterMaskBoundary(mask, study.boundary_jitter, study.seed * 7919u + salt);
  Frame f{seq.poses[t], ExtractContour(mask, study.contour), {}};
  f.described = Describe(f.contour, study.correspondence);
  if (colours) {
    f.described.appearance =
        ContourAppearance(f.contour, image, kAppearanceDepths, study.appearance_smoothing);
  }
  return f;
}

void Score(const Frame& a, const Frame& b, const CorrespondenceOptions& options,
           StageAccuracy* acc) {
  const CorrespondenceTruth truth = TrueCorrespondence(a.pose, a.contour, b.pose, b.contour);
  const Correspondence c = Correspond(a.described, b.described, options);
  const int scored = static_cast<int>(std::count(truth.valid.begin(), truth.valid.end(), true));
  acc->assignment +=
      scored * MatchAccuracy(ArcOfIndices(c.assignment, b.contour), truth, b.contour);
  acc->corrected += scored * MatchAccuracy(ArcOfIndices(c.corrected, b.contour), truth, b.contour);
  acc->final += scored * MatchAccuracy(c.target_arc, truth, b.contour);
  acc->swapped += scored * SwapFraction(c.target_arc, truth, b.contour);
  acc->points += scored;
  acc->junctions += truth.junctions;
  acc->hidden += truth.hidden;
  ++acc->pairs;
}

void Normalize(StageAccuracy* acc) {
  if (acc->points == 0) return;
  acc->assignment /= acc->points;
  acc->corrected /= acc->points;
  acc->final /= acc->points;
  acc->swapped /= acc->points;
}

}  // namespace

const char* PairKindName(PairKind kind) {
  switch (kind) {
    case PairKind::kConsecutive:
      return "consecutive";
    case PairKind::kFiveApart:
      return "5-apart";
    case PairKind::kCrossBody:
      return "cross-body";
  }
  return "?";
}

std::vector<CorrespondenceStudyRow> RunCorrespondenceStudy(
    const CorrespondenceStudyOptions& study) {
  std::vector<CorrespondenceStudyRow> rows;
  // Two bodies are two people: their pairs are matched without colours.
  CorrespondenceOptions cross_options = study.correspondence;
  cross_options.appearance_weight = 0;
  int max_start = 0;
  for (int t : study.start_frames) max_start = std::max(max_start, t);
  for (const std::string& motion : puppet::MotionNames()) {
    std::vector<puppet::Sequence> sequences;
    std::vector<puppet::SequenceOptions> options;
    for (const std::string& body : puppet::BodyPresetNames()) {
      puppet::SequenceOptions o;
      o.motion = motion;
      o.body = puppet::BodyPreset(body);
      o.frames = max_start + 6;
      o.timing.travel = 0.5;  // keep travelling figures on the canvas
      options.push_back(o);
      sequences.push_back(puppet::GenerateSequence(o));
    }
    const std::vector<std::string>& bodies = puppet::BodyPresetNames();
    int reference = 0;
    for (std::size_t k = 0; k < bodies.size(); ++k) {
      if (bodies[k] == study.reference_body) reference = static_cast<int>(k);
    }
    for (std::size_t k = 0; k < bodies.size(); ++k) {
      StageAccuracy consecutive, five, cross;
      for (int t : study.start_frames) {
        const unsigned salt = static_cast<unsigned>(k * 1000 + t);
        const Frame f0 = MakeFrame(sequences[k], options[k], t, study, salt);
        const Frame f1 = MakeFrame(sequences[k], options[k], t + 1, study, salt + 1);
        const Frame f5 = MakeFrame(sequences[k], options[k], t + 5, study, salt + 5);
        Score(f0, f1, study.correspondence, &consecutive);
        Score(f0, f5, study.correspondence, &five);
        if (static_cast<int>(k) != reference) {
          const Frame ref = MakeFrame(sequences[reference], options[reference], t, study, salt + 7);
          Score(f0, ref, cross_options, &cross);
        }
      }
      Normalize(&consecutive);
      Normalize(&five);
      rows.push_back({motion, bodies[k], PairKind::kConsecutive, consecutive});
      rows.push_back({motion, bodies[k], PairKind::kFiveApart, five});
      if (static_cast<int>(k) != reference) {
        Normalize(&cross);
        rows.push_back({motion, bodies[k], PairKind::kCrossBody, cross});
      }
    }
  }
  return rows;
}

std::vector<TrajectoryStudyRow> RunTrajectoryStudy(const CorrespondenceStudyOptions& study,
                                                   int frames, ChainMode mode) {
  std::vector<TrajectoryStudyRow> rows;
  for (const std::string& motion : puppet::MotionNames()) {
    std::vector<double> sum(frames, 0.0);
    int bodies = 0;
    for (const std::string& body : puppet::BodyPresetNames()) {
      puppet::SequenceOptions o;
      o.motion = motion;
      o.body = puppet::BodyPreset(body);
      o.frames = frames;
      o.timing.travel = 0.5;
      const puppet::Sequence seq = puppet::GenerateSequence(o);
      std::vector<Frame> f;
      std::vector<DescribedContour> described;
      for (int t = 0; t < frames; ++t) {
        f.push_back(MakeFrame(seq, o, t, study, static_cast<unsigned>(t)));
        described.push_back(f.back().described);
      }
      const std::vector<Points2> traj = ChainTrajectories(described, study.correspondence, mode);
      for (int t = 0; t < frames; ++t) {
        // Truth: frame 0's points followed by their material.
        const CorrespondenceTruth truth =
            TrueCorrespondence(f[0].pose, f[0].contour, f[t].pose, f[t].contour);
        const Eigen::VectorXd arc = ArcLengths(f[t].contour);
        Eigen::VectorXd predicted(traj[t].cols());
        for (Eigen::Index i = 0; i < traj[t].cols(); ++i) {
          predicted(i) = ProjectToPolygon(f[t].contour, arc, traj[t].col(i), 0,
                                          static_cast<int>(f[t].contour.cols()));
        }
        sum[t] += MatchAccuracy(predicted, truth, f[t].contour);
      }
      ++bodies;
    }
    TrajectoryStudyRow row;
    row.motion = motion;
    for (int t = 0; t < frames; ++t) row.accuracy_at.push_back(sum[t] / bodies);
    for (int t = 1; t < frames; ++t) row.mean += row.accuracy_at[t] / (frames - 1);
    rows.push_back(row);
  }
  return rows;
}

StageAccuracy TotalForKind(const std::vector<CorrespondenceStudyRow>& rows, PairKind kind,
                           const std::string& motion, const std::string& body) {
  StageAccuracy total;
  for (const CorrespondenceStudyRow& r : rows) {
    if (r.kind != kind || (!motion.empty() && r.motion != motion) ||
        (!body.empty() && r.body != body))
      continue;
    const StageAccuracy& a = r.accuracy;
    total.assignment += a.assignment * a.points;
    total.corrected += a.corrected * a.points;
    total.final += a.final * a.points;
    total.swapped += a.swapped * a.points;
    total.points += a.points;
    total.pairs += a.pairs;
    total.junctions += a.junctions;
    total.hidden += a.hidden;
  }
  Normalize(&total);
  return total;
}

}  // namespace cmotion
