#include "cmotion/eval/correspondence_study.h"

#include <algorithm>
#include <cmath>
#include <random>

#include <opencv2/imgproc.hpp>

#include "cmotion/eval/correspondence_truth.h"
#include "cmotion/puppet/sequence.h"

namespace cmotion {
namespace {

struct Frame {
  puppet::Pose pose;
  Contour contour;
};

// Moves boundary pixels in or out by up to `jitter` pixels (a blotchy,
// segmentation-like edge), deterministically from `seed`.
cv::Mat JitterBoundary(const cv::Mat& mask, double jitter, unsigned seed) {
  if (jitter <= 0) return mask;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  cv::Mat noise(mask.size(), CV_32F);
  for (int y = 0; y < noise.rows; ++y) {
    for (int x = 0; x < noise.cols; ++x) noise.at<float>(y, x) = static_cast<float>(u(rng));
  }
  cv::GaussianBlur(noise, noise, cv::Size(0, 0), 2.0);
  double lo = 0, hi = 0;
  cv::minMaxLoc(noise, &lo, &hi);
  noise *= static_cast<float>(jitter / std::max(std::abs(lo), std::abs(hi)));
  cv::Mat inside, outside;
  cv::distanceTransform(mask, inside, cv::DIST_L2, 3);
  cv::distanceTransform(255 - mask, outside, cv::DIST_L2, 3);
  cv::Mat out(mask.size(), CV_8UC1);
  for (int y = 0; y < mask.rows; ++y) {
    for (int x = 0; x < mask.cols; ++x) {
      const float signed_dist = mask.at<uchar>(y, x) ? inside.at<float>(y, x) - 0.5f
                                                     : -(outside.at<float>(y, x) - 0.5f);
      out.at<uchar>(y, x) = signed_dist + noise.at<float>(y, x) > 0 ? 255 : 0;
    }
  }
  return out;
}

Frame MakeFrame(const puppet::Sequence& seq, const puppet::SequenceOptions& o, int t,
                const CorrespondenceStudyOptions& study, unsigned salt) {
  cv::Mat mask;
  puppet::RenderPose(seq.poses[t], o.render, nullptr, &mask);
  mask = JitterBoundary(mask, study.boundary_jitter, study.seed * 7919u + salt);
  return {seq.poses[t], ExtractContour(mask, study.contour)};
}

void Score(const Frame& a, const Frame& b, const CorrespondenceOptions& options, StageAccuracy* acc) {
  const CorrespondenceTruth truth = TrueCorrespondence(a.pose, a.contour, b.pose, b.contour);
  const Correspondence c = Correspond(a.contour, b.contour, options);
  const int scored = static_cast<int>(std::count(truth.valid.begin(), truth.valid.end(), true));
  acc->assignment += scored * MatchAccuracy(ArcOfIndices(c.assignment, b.contour), truth, b.contour);
  acc->corrected += scored * MatchAccuracy(ArcOfIndices(c.corrected, b.contour), truth, b.contour);
  acc->final += scored * MatchAccuracy(c.target_arc, truth, b.contour);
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

std::vector<CorrespondenceStudyRow> RunCorrespondenceStudy(const CorrespondenceStudyOptions& study) {
  std::vector<CorrespondenceStudyRow> rows;
  int max_start = 0;
  for (int t : study.start_frames) max_start = std::max(max_start, t);
  for (const std::string& motion : puppet::MotionNames()) {
    StageAccuracy consecutive, five, cross;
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
      for (int t : study.start_frames) {
        const unsigned salt = static_cast<unsigned>(k * 1000 + t);
        const Frame f0 = MakeFrame(sequences[k], options[k], t, study, salt);
        const Frame f1 = MakeFrame(sequences[k], options[k], t + 1, study, salt + 1);
        const Frame f5 = MakeFrame(sequences[k], options[k], t + 5, study, salt + 5);
        Score(f0, f1, study.correspondence, &consecutive);
        Score(f0, f5, study.correspondence, &five);
        if (static_cast<int>(k) != reference) {
          const Frame ref = MakeFrame(sequences[reference], options[reference], t, study, salt + 7);
          Score(f0, ref, study.correspondence, &cross);
        }
      }
    }
    Normalize(&consecutive);
    Normalize(&five);
    Normalize(&cross);
    rows.push_back({motion, PairKind::kConsecutive, consecutive});
    rows.push_back({motion, PairKind::kFiveApart, five});
    rows.push_back({motion, PairKind::kCrossBody, cross});
  }
  return rows;
}

StageAccuracy TotalForKind(const std::vector<CorrespondenceStudyRow>& rows, PairKind kind) {
  StageAccuracy total;
  for (const CorrespondenceStudyRow& r : rows) {
    if (r.kind != kind) continue;
    const StageAccuracy& a = r.accuracy;
    total.assignment += a.assignment * a.points;
    total.corrected += a.corrected * a.points;
    total.final += a.final * a.points;
    total.points += a.points;
    total.pairs += a.pairs;
    total.junctions += a.junctions;
    total.hidden += a.hidden;
  }
  Normalize(&total);
  return total;
}

}  // namespace cmotion
