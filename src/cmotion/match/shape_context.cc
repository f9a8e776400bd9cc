#include "cmotion/match/shape_context.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <vector>

#include "cmotion/core/check.h"

namespace cmotion {
namespace {

// atan2 in [-pi, pi] to within 1e-5 rad: a minimax polynomial for atan on
// [0, 1] and octant symmetry. Several times faster than std::atan2, and far
// finer than an angular bin (30 degrees by default).
double FastAtan2(double y, double x) {
  const double ax = std::abs(x), ay = std::abs(y);
  const double lo = std::min(ax, ay), hi = std::max(ax, ay);
  if (hi == 0) return 0.0;
  const double t = lo / hi, t2 = t * t;
  const double r0 =
      t * (0.99997726 +
           t2 * (-0.33262347 +
                 t2 * (0.19354346 + t2 * (-0.11643287 + t2 * (0.05265332 - t2 * 0.01172120)))));
  double r = r0;
  if (ay > ax) r = std::numbers::pi / 2 - r;
  if (x < 0) r = std::numbers::pi - r;
  return y < 0 ? -r : r;
}

}  // namespace

void ShapeContextOptions::Check() const {
  CMOTION_CHECK(radial_bins >= 1 && radial_bins <= 64) << "ShapeContextOptions.radial_bins";
  CMOTION_CHECK(angular_bins >= 1 && angular_bins <= 360) << "ShapeContextOptions.angular_bins";
  CMOTION_CHECK(r_inner > 0 && r_outer > r_inner) << "ShapeContextOptions.r_inner/r_outer";
  CMOTION_CHECK(tangent_span >= 1) << "ShapeContextOptions.tangent_span";
}

namespace {

// The bins of an offset (dx, dy) from a query, for one contour's scale.
class Binning {
 public:
  Binning(const Contour& points, const ShapeContextOptions& options)
      : nr_(options.radial_bins), na_(options.angular_bins) {
    // Mean pairwise distance of the contour: the scale unit.
    const int n = static_cast<int>(points.cols());
    double total = 0;
    for (int i = 0; i < n; ++i) {
      for (int j = i + 1; j < n; ++j) total += (points.col(i) - points.col(j)).norm();
    }
    const double mean = total / (0.5 * n * (n - 1));
    CMOTION_CHECK_GT(mean, 0) << "all points coincide";
    // Squared radial edges in absolute units: edge_k = mean * r_inner * ratio^k.
    edge2_.resize(nr_ + 1);
    const double log_in = std::log(options.r_inner), log_out = std::log(options.r_outer);
    for (int k = 0; k <= nr_; ++k) {
      const double e = mean * std::exp(log_in + (log_out - log_in) * k / nr_);
      edge2_[k] = e * e;
    }
    for (int q = 1; q < na_ / 4; ++q) tan_edge_.push_back(std::tan(kTwoPi * q / na_));
  }
  int angular_bins() const { return na_; }

  // Radial bin of squared distance r2, or -1 when it is not counted.
  int Radial(double r2) const {
    if (r2 >= edge2_[nr_] || r2 < 1e-18) return -1;
    // First k with r2 < edge2[k + 1] (bin 0 also takes r < edge_0).
    int rb = 0;
    while (rb < nr_ - 1 && r2 >= edge2_[rb + 1]) ++rb;
    return rb;
  }

  // Angular bin of the offset (u, v), already in the query's frame: θ in
  // [0, 2π) counter-clockwise from +u, bins [k 2π/na, (k + 1) 2π/na).
  int Angular(double u, double v) const {
    if (na_ % 4 != 0) {
      double theta = FastAtan2(v, u);
      theta -= kTwoPi * std::floor(theta / kTwoPi);
      return std::min(na_ - 1, static_cast<int>(theta / kTwoPi * na_));
    }
    // By comparisons: quadrant q covers [q π/2, (q + 1) π/2), its lower
    // edge included (θ = π is quadrant 2); (x, y) is the offset rotated back
    // by q π/2, x > 0, y >= 0, and the bin inside it is found from
    // y against tan(edge) x.
    int quadrant;
    double x, y;
    if (u > 0 && v >= 0) {
      quadrant = 0, x = u, y = v;
    } else if (u <= 0 && v > 0) {
      quadrant = 1, x = v, y = -u;
    } else if (u < 0 && v <= 0) {
      quadrant = 2, x = -u, y = -v;
    } else {
      quadrant = 3, x = -v, y = u;
    }
    const int per_quadrant = na_ / 4;
    int inner = 0;
    while (inner < per_quadrant - 1 && y >= tan_edge_[inner] * x) ++inner;
    return quadrant * per_quadrant + inner;
  }

 private:
  static constexpr double kTwoPi = 2 * std::numbers::pi;
  int nr_, na_;
  std::vector<double> edge2_, tan_edge_;
};

// Coordinates of an offset in a point's tangent frame: (u, v) at angle
// θ − ref, ref the tangent's direction (0 for a zero tangent).
class TangentFrame {
 public:
  TangentFrame() = default;
  explicit TangentFrame(const Eigen::Vector2d& t) {
    const double ref = std::atan2(t.y(), t.x());
    c_ = std::cos(ref), s_ = std::sin(ref);
  }
  double U(double dx, double dy) const { return c_ * dx + s_ * dy; }
  double V(double dx, double dy) const { return c_ * dy - s_ * dx; }

 private:
  double c_ = 1, s_ = 0;
};

void Normalize(const std::vector<int>& counts, int counted, Eigen::MatrixXd* hist, int row) {
  if (counted == 0) return;
  for (std::size_t k = 0; k < counts.size(); ++k) {
    (*hist)(row, static_cast<Eigen::Index>(k)) = static_cast<double>(counts[k]) / counted;
  }
}

}  // namespace

Points2 ChordTangents(const Contour& points, int span) {
  const int n = static_cast<int>(points.cols());
  CMOTION_CHECK(n >= 1 && span >= 1);
  span %= n;
  Points2 tangents(2, n);
  for (int i = 0; i < n; ++i)
    tangents.col(i) = points.col((i + span) % n) - points.col((i + n - span) % n);
  return tangents;
}

Eigen::MatrixXd ShapeContextsAt(const Points2& queries, const Points2& query_tangents,
                                const Contour& points, const ShapeContextOptions& options) {
  options.Check();
  const int n = static_cast<int>(points.cols()), q_count = static_cast<int>(queries.cols());
  CMOTION_CHECK_GE(n, 2);
  CMOTION_CHECK_EQ(query_tangents.cols(), queries.cols());
  using Angles = ShapeContextOptions::Angles;
  const bool image = options.angles != Angles::kTangent;
  const bool tangent = options.angles != Angles::kImage;
  const Binning binning(points, options);
  const int na = binning.angular_bins(), single = options.radial_bins * na;
  // With both references the tangent bins follow the image ones.
  const int tangent_offset = image ? single : 0;
  Eigen::MatrixXd hist = Eigen::MatrixXd::Zero(q_count, options.bins());
  std::vector<int> counts(options.bins());
  for (int i = 0; i < q_count; ++i) {
    const TangentFrame f = tangent ? TangentFrame(query_tangents.col(i)) : TangentFrame();
    std::fill(counts.begin(), counts.end(), 0);
    int counted = 0;
    for (int j = 0; j < n; ++j) {
      const double dx = points(0, j) - queries(0, i), dy = points(1, j) - queries(1, i);
      const int rb = binning.Radial(dx * dx + dy * dy);
      if (rb < 0) continue;
      if (image) ++counts[rb * na + binning.Angular(dx, dy)];
      // The offset at angle θ − ref.
      if (tangent) ++counts[tangent_offset + rb * na + binning.Angular(f.U(dx, dy), f.V(dx, dy))];
      ++counted;
    }
    Normalize(counts, image && tangent ? 2 * counted : counted, &hist, i);
  }
  return hist;
}

Eigen::MatrixXd ShapeContexts(const Contour& points, const ShapeContextOptions& options) {
  const int n = static_cast<int>(points.cols());
  options.Check();
  CMOTION_CHECK_GE(n, 2);
  using Angles = ShapeContextOptions::Angles;
  const bool image = options.angles != Angles::kTangent;
  const bool tangent = options.angles != Angles::kImage;
  // Each pair is binned once: the offset j − i falls in the radial bin of
  // i − j; its image angle is half a turn away (with an even bin count the
  // bins are half-open, so the shift by π is exactly na/2 bins); its angle
  // from j's tangent is that of the negated offset in j's frame, exactly
  // what ShapeContextsAt computes from j.
  const Binning binning(points, options);
  const int na = binning.angular_bins(), half_turn = na / 2, bins = options.bins();
  const bool even = na % 2 == 0;
  const int tangent_offset = image ? options.radial_bins * na : 0;
  std::vector<TangentFrame> frame;
  if (tangent) {
    const Points2 tangents = ChordTangents(points, options.tangent_span);
    frame.reserve(n);
    for (int i = 0; i < n; ++i) frame.emplace_back(tangents.col(i));
  }
  std::vector<int> counts(static_cast<std::size_t>(n) * bins, 0), counted(n, 0);
  for (int i = 0; i < n; ++i) {
    int* ci = counts.data() + static_cast<std::ptrdiff_t>(i) * bins;
    for (int j = i + 1; j < n; ++j) {
      const double dx = points(0, j) - points(0, i), dy = points(1, j) - points(1, i);
      const int rb = binning.Radial(dx * dx + dy * dy);
      if (rb < 0) continue;
      int* cj = counts.data() + static_cast<std::ptrdiff_t>(j) * bins;
      if (image) {
        const int ab = binning.Angular(dx, dy);
        ++ci[rb * na + ab];
        ++cj[rb * na + (even ? (ab + half_turn) % na : binning.Angular(-dx, -dy))];
      }
      if (tangent) {
        const TangentFrame& fi = frame[i];
        const TangentFrame& fj = frame[j];
        ++ci[tangent_offset + rb * na + binning.Angular(fi.U(dx, dy), fi.V(dx, dy))];
        ++cj[tangent_offset + rb * na + binning.Angular(-fj.U(dx, dy), -fj.V(dx, dy))];
      }
      ++counted[i];
      ++counted[j];
    }
  }
  Eigen::MatrixXd hist = Eigen::MatrixXd::Zero(n, bins);
  std::vector<int> row(bins);
  for (int i = 0; i < n; ++i) {
    std::copy_n(counts.begin() + static_cast<std::ptrdiff_t>(i) * bins, bins, row.begin());
    Normalize(row, image && tangent ? 2 * counted[i] : counted[i], &hist, i);
  }
  return hist;
}

namespace {

constexpr int kLanes = 16;

// For each of the `rows` histograms x_i (rows of `x`, `stride` floats
// apart): out[i] = Σ_k x_ik y_k / (x_ik + y_k), in kLanes partial sums that
// the compiler keeps in vector registers. Cloned for AVX-512 and AVX2 and
// picked at run time, so the binary stays portable.
__attribute__((target_clones("avx512f", "avx2", "default"))) void CrossSums(const float* x,
                                                                            const float* y,
                                                                            int rows, int stride,
                                                                            float* out) {
  // The tiny guard turns 0/0 (a bin empty in both) into 0.
  constexpr float kTiny = 1e-30f;
  for (int i = 0; i < rows; ++i) {
    const float* xi = x + static_cast<std::ptrdiff_t>(i) * stride;
    float acc[kLanes] = {};
    for (int k0 = 0; k0 < stride; k0 += kLanes) {
      for (int l = 0; l < kLanes; ++l) {
        const float xv = xi[k0 + l], yv = y[k0 + l];
        acc[l] += xv * yv / (xv + yv + kTiny);
      }
    }
    float total = 0;
    for (int l = 0; l < kLanes; ++l) total += acc[l];
    out[i] = total;
  }
}

}  // namespace

namespace {

int PaddedStride(Eigen::Index bins) {
  return static_cast<int>((bins + kLanes - 1) / kLanes) * kLanes;
}

// Row-major single-precision copy of histograms, each padded with empty
// bins to `stride`. Bin values are counts / total in [0, 1], where float's
// 24-bit mantissa keeps the cost to ~1e-7.
Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> PaddedFloat(
    const Eigen::MatrixXd& h, int stride) {
  Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> out =
      Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>::Zero(h.rows(), stride);
  out.leftCols(h.cols()) = h.cast<float>();
  return out;
}

}  // namespace

Eigen::MatrixXd ChiSquaredCosts(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  CMOTION_CHECK_EQ(a.cols(), b.cols());
  const Eigen::Index na = a.rows(), nb = b.rows();
  const int stride = PaddedStride(a.cols());
  const auto af = PaddedFloat(a, stride), bf = PaddedFloat(b, stride);
  const Eigen::VectorXd sa = a.rowwise().sum(), sb = b.rowwise().sum();
  Eigen::MatrixXd cost(na, nb);
  // (x - y)² / (x + y) = (x + y) - 4xy / (x + y), so
  // cost = 1/2 (Σx + Σy) - 2 Σ xy / (x + y); bins where x + y = 0 add 0.
  std::vector<float> cross(na);
  for (Eigen::Index j = 0; j < nb; ++j) {
    CrossSums(af.data(), bf.data() + j * stride, static_cast<int>(na), stride, cross.data());
    for (Eigen::Index i = 0; i < na; ++i) {
      cost(i, j) = 0.5 * (sa(i) + sb(j)) - 2.0 * static_cast<double>(cross[i]);
    }
  }
  return cost;
}

ChiSquaredPairs::ChiSquaredPairs(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b)
    : stride_(PaddedStride(a.cols())),
      a_(PaddedFloat(a, stride_)),
      b_(PaddedFloat(b, stride_)),
      sum_a_(a.rowwise().sum()),
      sum_b_(b.rowwise().sum()) {
  CMOTION_CHECK_EQ(a.cols(), b.cols());
}

double ChiSquaredPairs::operator()(int i, int j) const {
  float cross = 0;
  CrossSums(a_.data() + static_cast<std::ptrdiff_t>(i) * stride_,
            b_.data() + static_cast<std::ptrdiff_t>(j) * stride_, 1, stride_, &cross);
  return 0.5 * (sum_a_(i) + sum_b_(j)) - 2.0 * static_cast<double>(cross);
}

}  // namespace cmotion
