#include "cmotion/match/correspondence.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <utility>

#include "cmotion/contour/contour.h"
#include "cmotion/core/check.h"
#include "cmotion/match/alignment_costs.h"
#include "cmotion/match/assignment.h"
#include "cmotion/match/crossed_limbs.h"
#include "cmotion/match/cycle_alignment.h"
#include "cmotion/match/order_correction.h"
#include "cmotion/match/stretch_costs.h"
#include "cmotion/match/tps.h"

namespace cmotion {

void CorrespondenceOptions::Check() const {
  shape_context.Check();
  CMOTION_CHECK(tps_lambda >= 0) << "CorrespondenceOptions.tps_lambda";
  CMOTION_CHECK(stretch_penalty >= 0) << "CorrespondenceOptions.stretch_penalty";
  CMOTION_CHECK(gap_open >= 0 && gap_extend >= 0) << "CorrespondenceOptions.gap_open / gap_extend";
  CMOTION_CHECK(turning_weight >= 0) << "CorrespondenceOptions.turning_weight";
  CMOTION_CHECK(appearance_weight >= 0) << "CorrespondenceOptions.appearance_weight";
  CMOTION_CHECK(density >= 1 && density <= 16) << "CorrespondenceOptions.density";
  CMOTION_CHECK(band >= 0) << "CorrespondenceOptions.band";
  CMOTION_CHECK(smoothing >= 0) << "CorrespondenceOptions.smoothing";
  CMOTION_CHECK(refine_control_points >= 3 && refine_lambda >= 0)
      << "CorrespondenceOptions.refine_control_points / refine_lambda";
  CMOTION_CHECK(limbs.candidates >= 0 && limbs.split_reach >= 0 && limbs.row_reach >= 0 &&
                limbs.context_weight >= 0 && limbs.skip_top >= 0 && limbs.skip_top < 1)
      << "CorrespondenceOptions.limbs";
}

namespace {

// The described contours checked against each other and the options;
// returns whether their colours are used (both carry them and the options
// weigh them).
bool CheckDescribed(const DescribedContour& da, const DescribedContour& db,
                    const CorrespondenceOptions& options) {
  const Eigen::MatrixXd& ha = da.histograms;
  const Eigen::MatrixXd& hb = db.histograms;
  const int na = static_cast<int>(da.points.cols()), nb = static_cast<int>(db.points.cols());
  CMOTION_CHECK(na >= 8 && nb >= 8) << "contours need at least 8 points";
  CMOTION_CHECK(ha.rows() == na && hb.rows() == nb && ha.cols() == options.shape_context.bins() &&
                hb.cols() == ha.cols())
      << "contours described with other shape-context options";
  const bool use_appearance =
      options.appearance_weight > 0 && da.appearance.size() > 0 && db.appearance.size() > 0;
  if (use_appearance) {
    CMOTION_CHECK(da.appearance.rows() == na && db.appearance.rows() == nb &&
                  da.appearance.cols() == db.appearance.cols())
        << "contours described with other appearance sizes";
  }
  return use_appearance;
}

// Eq. 1 on eq. 2's costs (or the prior in its place), then eq. 3–4.
Correspondence AssignAndCorrect(const Contour& a, const Contour& b, const Eigen::MatrixXd& cost,
                                const CorrespondenceOptions& options,
                                const std::vector<int>* prior) {
  const int na = static_cast<int>(a.cols());
  Correspondence result;
  if (prior != nullptr) {
    CMOTION_CHECK_EQ(static_cast<int>(prior->size()), na);
    result.assignment = *prior;
  } else {
    result.assignment = SolveAssignment(cost, 1.0).row_to_col;
  }
  result.corrected = result.assignment;
  result.error_match.assign(na, false);
  result.swapped.assign(na, false);
  if (options.correct_order && prior == nullptr) {
    OrderCorrection c = CorrectCyclicOrder(a, b, result.assignment, options.tps_lambda);
    result.error_match = std::move(c.error_match);
    result.corrected = std::move(c.corrected);
  }
  return result;
}

// Contour b as the final stage reads it: its arc lengths and the number of
// its dense positions (u per sample).
struct DenseTarget {
  DenseTarget(const Contour& contour, int density)
      : b(contour),
        arc(ArcLengths(contour)),
        perimeter(Perimeter(contour)),
        nb(static_cast<int>(contour.cols())),
        u(density),
        m(density * nb) {}
  const Contour& b;
  Eigen::VectorXd arc;
  double perimeter;
  int nb, u, m;
  // The dense position of b's sample j.
  int DenseOf(int j) const {
    return CyclicIndex(static_cast<int>(std::lround(arc(j) / perimeter * m)), m);
  }
};

// Without the final stage: each point's match at b's sample π'(i).
void SetSampleTargets(const DenseTarget& t, Correspondence* result) {
  for (int i = 0; i < static_cast<int>(result->corrected.size()); ++i) {
    const int j = result->corrected[i];
    result->target_arc(i) = j >= 0 ? t.arc(j) : std::numeric_limits<double>::quiet_NaN();
    result->target_points.col(i) =
        j >= 0 ? Eigen::Vector2d(t.b.col(j)) : Eigen::Vector2d::Constant(std::nan(""));
  }
}

// Dense position of a's point i, from the corrected match of the nearest
// consistent point.
int AnchorOf(const Correspondence& r, const DenseTarget& t, int i) {
  const int na = static_cast<int>(r.corrected.size()), m = t.m;
  for (int d = 0; d < na; ++d) {
    for (int q : {i + d, i - d}) {
      const int s2 = CyclicIndex(q, na);
      if (!r.error_match[s2] && r.corrected[s2] >= 0) {
        const double pos =
            t.arc(r.corrected[s2]) / t.perimeter * m - static_cast<double>(q - i) * m / na;
        return CyclicIndex(static_cast<int>(std::lround(pos)), m);
      }
    }
  }
  return CyclicIndex(static_cast<int>(std::lround(static_cast<double>(i) * m / na)), m);
}

// The band's centre: π' (order-preserving), in dense positions.
std::vector<int> BandCentre(const Correspondence& r, const DenseTarget& t) {
  const int na = static_cast<int>(r.corrected.size());
  std::vector<int> centre(na);
  for (int i = 0; i < na; ++i)
    centre[i] = r.corrected[i] >= 0 ? t.DenseOf(r.corrected[i]) : AnchorOf(r, t, i);
  return centre;
}

// Where the alignment searches: each point's match within half_width dense
// positions of its centre.
struct Band {
  std::vector<int> centre;
  int half_width;
};

// One pass of the alignment from a's point `start` anchored at `anchor`,
// within the band or, when it holds no path, over the whole contour.
template <class CostFn>
std::vector<double> AlignPass(const CostFn& cost, int na, const DenseTarget& t, const Band& band,
                              const CorrespondenceOptions& options, int start, int anchor) {
  std::vector<double> p =
      AlignCycles(na, t.m, cost, start, anchor, t.u, options.stretch_penalty, band.centre,
                  band.half_width, options.gap_open, options.gap_extend);
  if (p.empty()) {
    p = AlignCycles(na, t.m, cost, start, anchor, t.u, options.stretch_penalty, band.centre, t.m,
                    options.gap_open, options.gap_extend);
  }
  return p;
}

// The first round: two passes from starts half a cycle apart, so that
// neither start's anchoring matters; each half of a is taken from the pass
// that started farther from it.
std::vector<double> FirstRound(AlignmentCosts& costs, const Correspondence& r, const DenseTarget& t,
                               const Band& band, const CorrespondenceOptions& options) {
  const int na = static_cast<int>(r.corrected.size()), half = na / 2;
  auto cached = [&costs](int i, int k) { return costs.Cached(i, k); };
  const std::vector<double> first = AlignPass(cached, na, t, band, options, 0, AnchorOf(r, t, 0)),
                            second =
                                AlignPass(cached, na, t, band, options, half, AnchorOf(r, t, half));
  CMOTION_CHECK(!first.empty() && !second.empty()) << "alignment found no path";
  std::vector<double> pos(na);
  for (int i = 0; i < na; ++i) {
    const bool near_first_start = i < na / 4 || i >= na - na / 4;
    pos[i] = near_first_start ? second[i] : first[i];
  }
  return pos;
}

// Crossed limbs (frames of one video): two of a's limbs found the other
// way round on b, which the order-preserving alignment cannot follow,
// realigned swapped (match/crossed_limbs.h); marks the points moved.
void SwapLimbs(const Contour& a, const Contour& b, const AlignmentCosts& costs,
               const CorrespondenceOptions& options, int half_width, std::vector<double>* pos,
               Correspondence* result) {
  auto local = [&costs](int i, int k) { return costs.Limbs(i, k); };
  const StretchCosts stretch{options.stretch_penalty, options.gap_open, options.gap_extend,
                             half_width};
  for (int i : SwapCrossedLimbs(a, b, costs.u(), costs.colour_a(), costs.colour_b(), local,
                                options.limbs, stretch, pos)) {
    result->swapped[i] = true;
  }
}

// A refinement round: a warped by the TPS of the current matches, then one
// pass on the shape-context cost plus geometric_weight × the squared
// distance (in b's sample spacings) of the warped point to each dense one,
// from a's point 0 anchored where the last round put it (the first round
// took point 0 from its pass started half a cycle away): a second pass
// measured the same to 0.2 points (docs/paper-map.md).
std::vector<double> RefineRound(const Contour& a, AlignmentCosts& costs, const DenseTarget& t,
                                const CorrespondenceOptions& options,
                                const std::vector<double>& pos, Band* band) {
  const int na = static_cast<int>(a.cols()), m = t.m;
  std::vector<int> all(na);
  std::iota(all.begin(), all.end(), 0);
  const std::vector<int> control = EvenlySpread(all, options.refine_control_points);
  Points2 src(2, control.size()), matched(2, control.size());
  for (std::size_t k = 0; k < control.size(); ++k) {
    src.col(k) = a.col(control[k]);
    matched.col(k) = PointAtArc(t.b, t.arc, pos[control[k]] / m * t.perimeter);
  }
  const ThinPlateSpline warp(src, matched, options.refine_lambda);
  const Points2 warped = warp.Apply(a);
  const double spacing = t.perimeter / t.nb;
  const double g = options.geometric_weight / (spacing * spacing);
  const Contour& dense = costs.dense();
  auto combined = [&](int i, int k) {
    return costs.Cached(i, k) + g * (warped.col(i) - dense.col(k)).squaredNorm();
  };
  for (int i = 0; i < na; ++i)
    band->centre[i] = CyclicIndex(static_cast<int>(std::lround(pos[i])), m);
  std::vector<double> out = AlignPass(combined, na, t, *band, options, 0, band->centre[0]);
  CMOTION_CHECK(!out.empty()) << "alignment found no path";
  return out;
}

// The positions unwrapped to a non-decreasing sequence (steps within half
// a cycle).
void Unwrap(int m, std::vector<double>* pos) {
  std::vector<double>& p = *pos;
  for (std::size_t i = 1; i < p.size(); ++i) {
    while (p[i] < p[i - 1] - 0.5 * m) p[i] += m;
    while (p[i] > p[i - 1] + 0.5 * m) p[i] -= m;
  }
}

// Gaussian smoothing (σ = `smoothing` points) of the unwrapped positions
// along a, cyclically, not across a gap (or a seam of the two passes as
// long) or a step back (the ends of two limbs matched swapped).
std::vector<double> SmoothAlongSource(const std::vector<double>& pos, double smoothing, int u,
                                      int m) {
  const int na = static_cast<int>(pos.size());
  const int radius = std::max(1, static_cast<int>(std::ceil(3 * smoothing)));
  std::vector<double> smooth(na);
  // The unrolled position of point q (any integer).
  auto unrolled = [&](int q) {
    return pos[CyclicIndex(q, na)] + std::floor(static_cast<double>(q) / na) * m;
  };
  auto gap_after = [&](int q) {
    const double step = unrolled(q + 1) - unrolled(q);
    return step > 2 * u + 0.5 || step < -0.5;
  };
  std::vector<double> weight(radius + 1);
  for (int r = 0; r <= radius; ++r) weight[r] = std::exp(-0.5 * r * r / (smoothing * smoothing));
  for (int i = 0; i < na; ++i) {
    double acc = 0, wsum = 0;
    for (int dir : {-1, 1}) {
      for (int r = dir > 0 ? 1 : 0; r <= radius; ++r) {
        const int q = i + dir * r;
        if (r > 0 && gap_after(dir > 0 ? q - 1 : q)) break;
        acc += weight[r] * unrolled(q);
        wsum += weight[r];
      }
    }
    smooth[i] = acc / wsum;
  }
  return smooth;
}

// Each point's match from its dense position: arc length along b and the
// point there.
void SetDenseTargets(const std::vector<double>& pos, const DenseTarget& t, Correspondence* result) {
  for (int i = 0; i < static_cast<int>(pos.size()); ++i) {
    double sarc = std::fmod(pos[i] / t.m * t.perimeter, t.perimeter);
    if (sarc < 0) sarc += t.perimeter;
    result->target_arc(i) = sarc;
    result->target_points.col(i) = PointAtArc(t.b, t.arc, sarc);
  }
}

// Correspond, or, with `prior` (an index into b per point of a), the final
// stage alone around it: eq. 1–4, then the order-preserving alignment
// against a denser sampling of b, the crossed limbs, the refinement rounds
// with a geometric term, and the smoothing of the matches along a.
Correspondence CorrespondImpl(const DescribedContour& da, const DescribedContour& db,
                              const CorrespondenceOptions& options, const std::vector<int>* prior) {
  options.Check();
  const bool use_appearance = CheckDescribed(da, db, options);
  const Contour& a = da.points;
  const int na = static_cast<int>(a.cols());
  // Eq. 1–2, eq. 3–4.
  const Eigen::MatrixXd cost = ChiSquaredCosts(da.histograms, db.histograms);
  Correspondence result = AssignAndCorrect(a, db.points, cost, options, prior);
  result.target_arc.resize(na);
  result.target_points.resize(2, na);
  const DenseTarget target(db.points, options.density);
  if (!options.subsample) {
    SetSampleTargets(target, &result);
    return result;
  }
  // The final stage.
  AlignmentCosts costs(da, db, cost, options, use_appearance);
  Band band{BandCentre(result, target), options.band > 0 ? options.band * target.u : target.m};
  costs.KeepBand(band.centre, band.half_width);
  std::vector<double> pos = FirstRound(costs, result, target, band, options);
  if (use_appearance && options.swap_limbs) {
    SwapLimbs(a, db.points, costs, options, band.half_width, &pos, &result);
  }
  const int rounds =
      use_appearance && !options.refine_with_appearance ? 0 : options.refine_iterations;
  for (int round = 0; round < rounds; ++round) {
    pos = RefineRound(a, costs, target, options, pos, &band);
  }
  Unwrap(target.m, &pos);
  if (options.smoothing > 0) pos = SmoothAlongSource(pos, options.smoothing, target.u, target.m);
  SetDenseTargets(pos, target, &result);
  return result;
}

}  // namespace

TurningMatrix TurningAngles(const Contour& points, int unit, int scales) {
  CMOTION_CHECK(unit >= 1 && scales >= 1);
  const int n = static_cast<int>(points.cols());
  TurningMatrix turn(n, scales);
  for (int s = 0; s < scales; ++s) {
    const int span = unit << s;
    // The chords join points smoothed over half the span, so that boundary
    // noise at the chords' ends does not turn them.
    const Contour q = SmoothClosed(points, 0.5 * span);
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector2d in = q.col(i) - q.col(CyclicIndex(i - span, n));
      const Eigen::Vector2d out = q.col(CyclicIndex(i + span, n)) - q.col(i);
      turn(i, s) = std::atan2(in.x() * out.y() - in.y() * out.x(), in.dot(out));
    }
  }
  return turn;
}

DescribedContour Describe(const Contour& points, const CorrespondenceOptions& options) {
  return {points, ShapeContexts(points, options.shape_context), {}};
}

Eigen::MatrixXd ContourAppearance(const Contour& points, const cv::Mat& image,
                                  const std::vector<double>& depths, double smoothing) {
  CMOTION_CHECK(image.type() == CV_8UC3 || image.type() == CV_8UC4) << "appearance image type";
  CMOTION_CHECK_GE(smoothing, 0) << "appearance smoothing";
  const Contour smoothed = SmoothClosed(points, smoothing);
  const int n = static_cast<int>(smoothed.cols());
  const int channels = image.channels();
  CMOTION_CHECK_GE(n, 3);
  // Inward: (−t_y, t_x) for a polygon of positive signed area.
  const double sign = SignedArea2(smoothed) > 0 ? 1.0 : -1.0;
  const Points2 chords = ChordTangents(smoothed, 2);
  Eigen::MatrixXd out(n, 3 * static_cast<Eigen::Index>(depths.size()));
  for (int i = 0; i < n; ++i) {
    Eigen::Vector2d t = chords.col(i);
    const double len = t.norm();
    t = len > 0 ? Eigen::Vector2d(t / len) : Eigen::Vector2d(1, 0);
    const Eigen::Vector2d inward = sign * Eigen::Vector2d(-t.y(), t.x());
    for (std::size_t d = 0; d < depths.size(); ++d) {
      const Eigen::Vector2d p = smoothed.col(i) + depths[d] * inward;
      const double x = std::clamp(p.x(), 0.0, image.cols - 1.001),
                   y = std::clamp(p.y(), 0.0, image.rows - 1.001);
      const int x0 = static_cast<int>(x), y0 = static_cast<int>(y);
      const double fx = x - x0, fy = y - y0;
      const uchar* row0 = image.ptr<uchar>(y0) + x0 * channels;
      const uchar* row1 = image.ptr<uchar>(y0 + 1) + x0 * channels;
      for (int c = 0; c < 3; ++c) {
        const double v = (1 - fy) * ((1 - fx) * row0[c] + fx * row0[channels + c]) +
                         fy * ((1 - fx) * row1[c] + fx * row1[channels + c]);
        out(i, 3 * static_cast<Eigen::Index>(d) + c) = v / 255.0;
      }
    }
  }
  return out;
}

Correspondence Correspond(const DescribedContour& a, const DescribedContour& b,
                          const CorrespondenceOptions& options) {
  return CorrespondImpl(a, b, options, nullptr);
}

Correspondence Correspond(const Contour& a, const Contour& b,
                          const CorrespondenceOptions& options) {
  return Correspond(Describe(a, options), Describe(b, options), options);
}

Correspondence CorrespondNear(const DescribedContour& a, const DescribedContour& b,
                              const std::vector<int>& prior, const CorrespondenceOptions& options) {
  for (int j : prior) CMOTION_CHECK(j >= 0 && j < b.points.cols()) << "prior index out of range";
  return CorrespondImpl(a, b, options, &prior);
}

Correspondence CorrespondNear(const Contour& a, const Contour& b, const std::vector<int>& prior,
                              const CorrespondenceOptions& options) {
  return CorrespondNear(Describe(a, options), Describe(b, options), prior, options);
}

}  // namespace cmotion
