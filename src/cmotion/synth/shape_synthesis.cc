#include "cmotion/synth/shape_synthesis.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "cmotion/contour/contour.h"
#include "cmotion/core/check.h"
#include "cmotion/core/error.h"

namespace cmotion {

const std::vector<std::string>& SynthesisNames() {
  static const std::vector<std::string> names = {"displacement", "lever", "segments"};
  return names;
}

Synthesis SynthesisByName(const std::string& name) {
  if (name == "displacement") return Synthesis::kDisplacement;
  if (name == "lever") return Synthesis::kLever;
  if (name == "segments") return Synthesis::kSegments;
  throw InputError("--synthesis",
                   "unknown formulation '" + name + "' (known: displacement, lever, segments)");
}

namespace {

// The similarity (angle, scale) that best carries the reference points
// within w samples of `centre` from frame 0 (ref0) to frame t (ref_t),
// about their centroids.
struct WindowSimilarity {
  double angle = 0;
  double scale = 1;
};
WindowSimilarity FitWindow(const Points2& ref0, const Points2& ref_t, int centre, int w) {
  const int n_ref = static_cast<int>(ref0.cols());
  Eigen::Vector2d m0 = Eigen::Vector2d::Zero(), mt = Eigen::Vector2d::Zero();
  for (int k = -w; k <= w; ++k) {
    const int j = CyclicIndex(centre + k, n_ref);
    m0 += ref0.col(j);
    mt += ref_t.col(j);
  }
  m0 /= 2 * w + 1;
  mt /= 2 * w + 1;
  double dot = 0, cross = 0, n0 = 0, nt = 0;
  for (int k = -w; k <= w; ++k) {
    const int j = CyclicIndex(centre + k, n_ref);
    const Eigen::Vector2d u = ref0.col(j) - m0, v = ref_t.col(j) - mt;
    dot += u.dot(v);
    cross += u.x() * v.y() - u.y() * v.x();
    n0 += u.squaredNorm();
    nt += v.squaredNorm();
  }
  return {std::atan2(cross, dot), n0 > 0 ? std::sqrt(nt / n0) : 1.0};
}

Eigen::Vector2d Rotated(const Eigen::Vector2d& v, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

}  // namespace

void ShapeSynthesisOptions::Check() const {
  CMOTION_CHECK_GE(window, 1) << "ShapeSynthesisOptions.window";
  CMOTION_CHECK(anchor_weight > 0) << "ShapeSynthesisOptions.anchor_weight";
  CMOTION_CHECK(lever_window > 0 && lever_window < 0.5) << "ShapeSynthesisOptions.lever_window";
  CMOTION_CHECK(lever_min > 0 && lever_min <= 1 && lever_max >= 1)
      << "ShapeSynthesisOptions.lever_min/max";
  CMOTION_CHECK(lever_taper >= 0) << "ShapeSynthesisOptions.lever_taper";
  CMOTION_CHECK(width_turn >= 0 && width_turn <= 1) << "ShapeSynthesisOptions.width_turn";
}

void RootTrackOptions::Check() const {
  CMOTION_CHECK(hip_height >= 0 && hip_height <= 1) << "RootTrackOptions.hip_height";
  CMOTION_CHECK(huber > 0) << "RootTrackOptions.huber";
  CMOTION_CHECK_GE(iterations, 1) << "RootTrackOptions.iterations";
}

Eigen::Vector2d RestRoot(const Points2& points, double hip_height) {
  const Eigen::Index n = points.cols();
  CMOTION_CHECK_GE(n, 1);
  std::vector<double> xs(n);
  for (Eigen::Index j = 0; j < n; ++j) xs[j] = points(0, j);
  std::nth_element(xs.begin(), xs.begin() + n / 2, xs.end());
  const double top = points.row(1).minCoeff(), bottom = points.row(1).maxCoeff();
  return {xs[n / 2], bottom - hip_height * std::max(1.0, bottom - top)};
}

std::vector<Eigen::Vector2d> TrackRoot(const std::vector<Points2>& trajectories,
                                       const RootTrackOptions& options) {
  options.Check();
  CMOTION_CHECK(!trajectories.empty()) << "no trajectories";
  const Points2& first = trajectories[0];
  const Eigen::Index n = first.cols();
  CMOTION_CHECK_GE(n, 3);
  const double height = std::max(1.0, first.row(1).maxCoeff() - first.row(1).minCoeff());
  const Eigen::Vector2d root0 = RestRoot(first, options.hip_height);
  std::vector<Eigen::Vector2d> root = {root0};
  root.reserve(trajectories.size());
  const Eigen::VectorXd d0 = (first.colwise() - root0).colwise().norm().transpose();
  const double c = options.huber * height;
  for (std::size_t t = 1; t < trajectories.size(); ++t) {
    const Points2& p = trajectories[t];
    CMOTION_CHECK_EQ(p.cols(), n);
    Eigen::Vector2d r = root.back();
    for (int it = 0; it < options.iterations; ++it) {
      // Minimize Σ ρ(|r − p_j| − d0_j): normal equations of the linearized
      // residuals, each weighted by Huber's w = min(1, c / |residual|).
      Eigen::Matrix2d a = Eigen::Matrix2d::Zero();
      Eigen::Vector2d b = Eigen::Vector2d::Zero();
      for (Eigen::Index j = 0; j < n; ++j) {
        const Eigen::Vector2d v = r - p.col(j);
        const double dist = v.norm();
        if (dist < 1e-9) continue;
        const double res = dist - d0(j);
        const Eigen::Vector2d g = v / dist;
        const double w = std::abs(res) < c ? 1.0 : c / std::abs(res);
        a += w * g * g.transpose();
        b -= w * res * g;
      }
      const double det = a(0, 0) * a(1, 1) - a(0, 1) * a(1, 0);
      if (std::abs(det) < 1e-12) break;
      const Eigen::Vector2d step((a(1, 1) * b.x() - a(0, 1) * b.y()) / det,
                                 (a(0, 0) * b.y() - a(1, 0) * b.x()) / det);
      r += step;
      if (step.norm() < 1e-4) break;
    }
    root.push_back(r);
  }
  return root;
}

ShapeSynthesizer::ShapeSynthesizer(const Contour& photo, const Eigen::VectorXd& partner_index,
                                   int n_ref, double height_ratio,
                                   const ShapeSynthesisOptions& options,
                                   const RootTrackOptions& root_options)
    : photo_(photo),
      partner_(partner_index),
      n_ref_(n_ref),
      ratio_(height_ratio),
      options_(options),
      root_options_(root_options) {
  options_.Check();
  root_options_.Check();
  const int n = static_cast<int>(photo_.cols());
  CMOTION_CHECK_GE(n, 3);
  CMOTION_CHECK_EQ(partner_.size(), n);
  CMOTION_CHECK_GE(n_ref_, 3);
  photo_root_ = RestRoot(photo_, root_options_.hip_height);
  // Unit normals of S_1 from chords over ±3 points.
  const Points2 chords = ChordTangents(photo_, 3);
  normals_.resize(2, n);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d chord = chords.col(i);
    const double length = chord.norm();
    normals_.col(i) = length > 0 ? Eigen::Vector2d(Eigen::Vector2d(-chord.y(), chord.x()) / length)
                                 : Eigen::Vector2d(Eigen::Vector2d::Zero());
  }
  if (options_.method != Synthesis::kSegments) return;  // no system to factor
  // Normal equations of Σ_i |q_{i+1} − q_i − g_i|² + λ Σ_i |q_i − d_i|²:
  // (DᵀD + λ I) q = Dᵀ g + λ d, the same for x and y and for every frame.
  std::vector<Eigen::Triplet<double>> t;
  for (int i = 0; i < n; ++i) {
    t.emplace_back(i, i, 2.0 + options_.anchor_weight);
    t.emplace_back(i, CyclicIndex(i + 1, n), -1.0);
    t.emplace_back(i, CyclicIndex(i - 1, n), -1.0);
  }
  Eigen::SparseMatrix<double> a(n, n);
  a.setFromTriplets(t.begin(), t.end());
  solver_.compute(a);
  CMOTION_CHECK(solver_.info() == Eigen::Success) << "shape synthesis system";
}

Eigen::Vector2d ShapeSynthesizer::Partner(const Points2& ref, int i) const {
  const double f = partner_(i) - std::floor(partner_(i));
  const int j = CyclicIndex(static_cast<int>(std::floor(partner_(i))), n_ref_);
  return (1 - f) * ref.col(j) + f * ref.col(CyclicIndex(j + 1, n_ref_));
}

Points2 ShapeSynthesizer::PartnerPoints(const Points2& ref) const {
  CMOTION_CHECK_EQ(ref.cols(), n_ref_);
  Points2 out(2, photo_.cols());
  for (Eigen::Index i = 0; i < photo_.cols(); ++i) out.col(i) = Partner(ref, static_cast<int>(i));
  return out;
}

Eigen::VectorXd ShapeSynthesizer::LocalLengthRatios(const Points2& ref0) const {
  // Photo arc length per reference arc length between the partners of the
  // points w samples before and after: (spacing of S_1) / (partner slope ×
  // spacing of M_0).
  const int n = static_cast<int>(photo_.cols());
  const int w = std::max(1, static_cast<int>(std::lround(options_.lever_window * n)));
  const double photo_spacing = Perimeter(photo_) / n, ref_spacing = Perimeter(ref0) / n_ref_;
  Eigen::VectorXd ratio(n);
  for (int i = 0; i < n; ++i) {
    double span = partner_(CyclicIndex(i + w, n)) - partner_(CyclicIndex(i - w, n));
    span -= n_ref_ * std::floor(span / n_ref_);  // partners advance along M_0
    const double slope = span / (2 * w);
    ratio(i) =
        slope > 0 ? photo_spacing / (slope * ref_spacing) : std::numeric_limits<double>::infinity();
  }
  return ratio;
}

Eigen::VectorXd ShapeSynthesizer::LeverScales(const Points2& ref0) const {
  // Within [lever_min, lever_max] times the height ratio the local ratio is
  // taken as it is. Beyond, the outlines do not match there (another pose
  // or view, limbs merged in the reference): the scale goes back to the
  // height ratio, linearly over lever_taper times the limit's distance from
  // 1 (0: held at the limit).
  const double lo = options_.lever_min, hi = options_.lever_max, taper = options_.lever_taper;
  Eigen::VectorXd scale = LocalLengthRatios(ref0) / ratio_;
  for (Eigen::Index i = 0; i < scale.size(); ++i) {
    const double x = scale(i);
    double s = x;
    if (x > hi) s = taper == 0 ? hi : std::max(1.0, hi - (x - hi) / taper);
    if (x < lo) s = taper == 0 ? lo : std::min(1.0, lo + (lo - x) / taper);
    scale(i) = s * ratio_;
  }
  return scale;
}

double ShapeSynthesizer::BeyondLeverLimits(const Points2& ref0) const {
  const double lo = options_.lever_min * ratio_, hi = options_.lever_max * ratio_;
  const Eigen::VectorXd r = LocalLengthRatios(ref0);
  if (r.size() == 0) return 0;
  return static_cast<double>(((r.array() < lo) || (r.array() > hi)).count()) /
         static_cast<double>(r.size());
}

Points2 ShapeSynthesizer::Synthesize(const Points2& ref0, const Points2& ref_t,
                                     const Eigen::Vector2d& root_shift) const {
  CMOTION_CHECK_EQ(ref0.cols(), n_ref_);
  CMOTION_CHECK_EQ(ref_t.cols(), n_ref_);
  const int n = static_cast<int>(photo_.cols());
  // D_i: each partner's displacement from frame 0 to t.
  const Points2 partners0 = PartnerPoints(ref0);
  const Points2 moved = PartnerPoints(ref_t) - partners0;
  Points2 target(2, n);
  if (options_.method == Synthesis::kLever) {
    // d_i = ratio Δroot + s_i (D_i − Δroot).
    const Eigen::VectorXd scale = LeverScales(ref0);
    for (int i = 0; i < n; ++i) {
      target.col(i) = photo_.col(i) + ratio_ * root_shift + scale(i) * (moved.col(i) - root_shift);
    }
    if (options_.width_turn > 0) {
      // The photo point's offset across its outline from where the lever
      // puts its partner (relative to each figure's rest root) turns with
      // the partner's window: a limb thinner or thicker than the
      // reference's keeps its own width as it swings.
      const Eigen::Vector2d ref_root = RestRoot(ref0, root_options_.hip_height);
      for (int i = 0; i < n; ++i) {
        const Eigen::Vector2d offset =
            (photo_.col(i) - photo_root_) - scale(i) * (partners0.col(i) - ref_root);
        const Eigen::Vector2d normal = normals_.col(i);
        const double across = normal.dot(offset);
        const int centre = static_cast<int>(std::lround(partner_(i)));
        const double angle = FitWindow(ref0, ref_t, centre, options_.window).angle;
        target.col(i) += options_.width_turn * across * (Rotated(normal, angle) - normal);
      }
    }
    return target;
  }
  // Displacement targets d_i = ratio D_i.
  target = photo_ + ratio_ * moved;
  if (options_.method == Synthesis::kDisplacement) return target;

  // The similarity of each photo segment (i, i+1): fitted to the reference
  // points within `window` samples of the segment's partner (the midpoint
  // of its two ends' partners), frame 0 to t.
  const int w = options_.window;
  Points2 g(2, n);
  for (int i = 0; i < n; ++i) {
    const int i1 = CyclicIndex(i + 1, n);
    double p0 = partner_(i), p1 = partner_(i1);
    if (p1 < p0 - 0.5 * n_ref_) p1 += n_ref_;
    if (p1 > p0 + 0.5 * n_ref_) p1 -= n_ref_;
    const int centre = static_cast<int>(std::lround(0.5 * (p0 + p1)));
    const WindowSimilarity fit = FitWindow(ref0, ref_t, centre, w);
    const double s = options_.scale ? std::clamp(fit.scale, 0.5, 2.0) : 1.0;
    g.col(i) = s * Rotated(photo_.col(i1) - photo_.col(i), fit.angle);
  }
  // Right-hand side Dᵀ g + λ d, with (D q)_i = q_{i+1} − q_i.
  Eigen::MatrixXd rhs(n, 2);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d r =
        g.col(CyclicIndex(i - 1, n)) - g.col(i) + options_.anchor_weight * target.col(i);
    rhs.row(i) = r.transpose();
  }
  const Eigen::MatrixXd q = solver_.solve(rhs);
  return q.transpose();
}

}  // namespace cmotion
