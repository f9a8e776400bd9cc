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

// The batch kernels below bin many offsets at once, one array pass per bin
// edge, without branches, so that the compiler vectorizes them (cloned for
// AVX2 and picked at run time). They decide exactly as the comparisons of
// the definitions in their comments.

// out[j] = radial bin of the squared distance r2[j]: the first k with
// r2 < edge2[k + 1] (bin 0 also takes r < edge_0), or -1 when r2 is at or
// beyond the outer edge or is (near) zero.
__attribute__((target_clones("avx2", "default"))) void RadialBins(const double* r2, int count,
                                                                  const double* edge2, int nr,
                                                                  int* out) {
  for (int j = 0; j < count; ++j) out[j] = 0;
  for (int k = 1; k < nr; ++k) {
    const double e = edge2[k];
    for (int j = 0; j < count; ++j) out[j] += r2[j] >= e ? 1 : 0;
  }
  const double outer = edge2[nr];
  for (int j = 0; j < count; ++j) out[j] = (r2[j] >= outer) | (r2[j] < 1e-18) ? -1 : out[j];
}

// out[j] = angular bin of the offset (u[j], v[j]) for a bin count that is a
// multiple of 4: quadrant q covers [q π/2, (q + 1) π/2), its lower edge
// included (θ = π is quadrant 2); (x, y) is the offset rotated back by
// q π/2, x > 0, y >= 0, and the bin inside the quadrant is the number of
// inner edges e with y >= tan(e) x. x and y are scratch of `count` values.
__attribute__((target_clones("avx2", "default"))) void QuadrantBins(const double* u,
                                                                    const double* v, int count,
                                                                    const double* tan_edge,
                                                                    int per_quadrant, double* x,
                                                                    double* y, int* out) {
  for (int j = 0; j < count; ++j) {
    const double uj = u[j], vj = v[j];
    const bool q0 = (uj > 0) & (vj >= 0), q1 = (uj <= 0) & (vj > 0), q2 = (uj < 0) & (vj <= 0);
    // One select at a time (a nested conditional is not if-converted).
    double xj = -vj, yj = uj;
    int q = 3;
    xj = q2 ? -uj : xj, yj = q2 ? -vj : yj, q = q2 ? 2 : q;
    xj = q1 ? vj : xj, yj = q1 ? -uj : yj, q = q1 ? 1 : q;
    xj = q0 ? uj : xj, yj = q0 ? vj : yj, q = q0 ? 0 : q;
    x[j] = xj, y[j] = yj, out[j] = q * per_quadrant;
  }
  for (int k = 0; k < per_quadrant - 1; ++k) {
    const double t = tan_edge[k];
    for (int j = 0; j < count; ++j) out[j] += y[j] >= t * x[j] ? 1 : 0;
  }
}

// Σ_{i < j} |p_j − p_i| over the n points (px, py), in kSumLanes partial
// sums that the compiler keeps in vector registers (cloned for AVX2).
constexpr int kSumLanes = 8;
__attribute__((target_clones("avx2", "default"))) double SumOfDistances(const double* px,
                                                                        const double* py, int n) {
  double acc[kSumLanes] = {};
  for (int i = 0; i < n; ++i) {
    const int rest = n - 1 - i;
    const double* xs = px + i + 1;
    const double* ys = py + i + 1;
    int t = 0;
    for (; t + kSumLanes <= rest; t += kSumLanes) {
      for (int l = 0; l < kSumLanes; ++l) {
        const double dx = xs[t + l] - px[i], dy = ys[t + l] - py[i];
        acc[l] += std::sqrt(dx * dx + dy * dy);
      }
    }
    for (; t < rest; ++t) {
      const double dx = xs[t] - px[i], dy = ys[t] - py[i];
      acc[t % kSumLanes] += std::sqrt(dx * dx + dy * dy);
    }
  }
  double total = 0;
  for (double v : acc) total += v;
  return total;
}

// The bins of offsets from a query, for one contour's scale.
class Binning {
 public:
  Binning(const std::vector<double>& px, const std::vector<double>& py,
          const ShapeContextOptions& options)
      : nr_(options.radial_bins), na_(options.angular_bins) {
    // Mean pairwise distance of the contour: the scale unit.
    const int n = static_cast<int>(px.size());
    const double total = SumOfDistances(px.data(), py.data(), n);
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

  void Radial(const double* r2, int count, int* out) const {
    RadialBins(r2, count, edge2_.data(), nr_, out);
  }

  // Angular bins of the offsets (u, v), already in the query's frame: θ in
  // [0, 2π) counter-clockwise from +u, bins [k 2π/na, (k + 1) 2π/na). Bin
  // counts that are not a multiple of 4 take the polynomial atan2.
  void Angular(const double* u, const double* v, int count, double* x, double* y, int* out) const {
    if (na_ % 4 == 0) {
      QuadrantBins(u, v, count, tan_edge_.data(), na_ / 4, x, y, out);
      return;
    }
    for (int j = 0; j < count; ++j) {
      double theta = FastAtan2(v[j], u[j]);
      theta -= kTwoPi * std::floor(theta / kTwoPi);
      out[j] = std::min(na_ - 1, static_cast<int>(theta / kTwoPi * na_));
    }
  }

 private:
  static constexpr double kTwoPi = 2 * std::numbers::pi;
  int nr_, na_;
  std::vector<double> edge2_, tan_edge_;
};

// Per-offset arrays for one query's row of offsets.
struct Row {
  explicit Row(int n)
      : dx(n), dy(n), r2(n), u(n), v(n), x(n), y(n), radial(n), image(n), own(n), other(n) {}
  std::vector<double> dx, dy, r2, u, v, x, y;
  std::vector<int> radial, image, own, other;
};

// The rotation taking a direction to the query's tangent frame: offsets
// (dx, dy) have coordinates u = c dx + s dy, v = c dy − s dx there, at angle
// θ − ref, ref the tangent's direction (0 for a zero tangent).
void TangentRotation(const Points2& tangents, std::vector<double>* c, std::vector<double>* s) {
  const int n = static_cast<int>(tangents.cols());
  c->resize(n);
  s->resize(n);
  for (int i = 0; i < n; ++i) {
    const double ref = std::atan2(tangents(1, i), tangents(0, i));
    (*c)[i] = std::cos(ref);
    (*s)[i] = std::sin(ref);
  }
}

// Offsets in the frame rotated by (c, s), negated when `negate`; c and s
// are per offset (stride 1) or one value (stride 0).
void Rotate(const Row& row, int count, const double* c, const double* s, int stride, bool negate,
            double* u, double* v) {
  const double sign = negate ? -1.0 : 1.0;
  for (int t = 0; t < count; ++t) {
    const double ct = c[t * stride], st = s[t * stride];
    u[t] = sign * (ct * row.dx[t] + st * row.dy[t]);
    v[t] = sign * (ct * row.dy[t] - st * row.dx[t]);
  }
}

void Normalize(const int* counts, int bins, int counted, Eigen::MatrixXd* hist, int row) {
  if (counted == 0) return;
  for (int k = 0; k < bins; ++k) (*hist)(row, k) = static_cast<double>(counts[k]) / counted;
}

void Coordinates(const Points2& points, std::vector<double>* px, std::vector<double>* py) {
  const int n = static_cast<int>(points.cols());
  px->resize(n);
  py->resize(n);
  for (int i = 0; i < n; ++i) (*px)[i] = points(0, i), (*py)[i] = points(1, i);
}

}  // namespace

Eigen::MatrixXd ShapeContextsAt(const Points2& queries, const Points2& query_tangents,
                                const Contour& points, const ShapeContextOptions& options) {
  options.Check();
  const int n = static_cast<int>(points.cols()), q_count = static_cast<int>(queries.cols());
  CMOTION_CHECK_GE(n, 2);
  CMOTION_CHECK_EQ(query_tangents.cols(), queries.cols());
  using Angles = ShapeContextOptions::Angles;
  const bool image = options.angles != Angles::kTangent;
  const bool tangent = options.angles != Angles::kImage;
  std::vector<double> px, py, c, s;
  Coordinates(points, &px, &py);
  if (tangent) TangentRotation(query_tangents, &c, &s);
  const Binning binning(px, py, options);
  const int na = binning.angular_bins(), bins = options.bins();
  // With both references the tangent bins follow the image ones.
  const int tangent_offset = image ? options.radial_bins * na : 0;
  Eigen::MatrixXd hist = Eigen::MatrixXd::Zero(q_count, bins);
  std::vector<int> counts(bins);
  Row row(n);
  for (int i = 0; i < q_count; ++i) {
    const double qx = queries(0, i), qy = queries(1, i);
    for (int j = 0; j < n; ++j) {
      row.dx[j] = px[j] - qx, row.dy[j] = py[j] - qy;
      row.r2[j] = row.dx[j] * row.dx[j] + row.dy[j] * row.dy[j];
    }
    binning.Radial(row.r2.data(), n, row.radial.data());
    if (image)
      binning.Angular(row.dx.data(), row.dy.data(), n, row.x.data(), row.y.data(),
                      row.image.data());
    if (tangent) {
      Rotate(row, n, &c[i], &s[i], 0, false, row.u.data(), row.v.data());
      binning.Angular(row.u.data(), row.v.data(), n, row.x.data(), row.y.data(), row.own.data());
    }
    std::fill(counts.begin(), counts.end(), 0);
    int counted = 0;
    for (int j = 0; j < n; ++j) {
      const int rb = row.radial[j];
      if (rb < 0) continue;
      if (image) ++counts[rb * na + row.image[j]];
      if (tangent) ++counts[tangent_offset + rb * na + row.own[j]];
      ++counted;
    }
    Normalize(counts.data(), bins, image && tangent ? 2 * counted : counted, &hist, i);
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
  std::vector<double> px, py, c, s;
  Coordinates(points, &px, &py);
  if (tangent) TangentRotation(ChordTangents(points, options.tangent_span), &c, &s);
  const Binning binning(px, py, options);
  const int na = binning.angular_bins(), half_turn = na / 2, bins = options.bins();
  const bool even = na % 2 == 0;
  const int tangent_offset = image ? options.radial_bins * na : 0;
  std::vector<int> counts(static_cast<std::size_t>(n) * bins, 0), counted(n, 0);
  Row row(n);
  std::vector<int> back(n);
  for (int i = 0; i < n; ++i) {
    // Offsets to j = i + 1 + t.
    const int rest = n - 1 - i;
    for (int t = 0; t < rest; ++t) {
      row.dx[t] = px[i + 1 + t] - px[i], row.dy[t] = py[i + 1 + t] - py[i];
      row.r2[t] = row.dx[t] * row.dx[t] + row.dy[t] * row.dy[t];
    }
    binning.Radial(row.r2.data(), rest, row.radial.data());
    if (image) {
      binning.Angular(row.dx.data(), row.dy.data(), rest, row.x.data(), row.y.data(),
                      row.image.data());
      if (even) {
        for (int t = 0; t < rest; ++t) {
          const int shifted = row.image[t] + half_turn;
          back[t] = shifted >= na ? shifted - na : shifted;
        }
      } else {
        for (int t = 0; t < rest; ++t) row.u[t] = -row.dx[t], row.v[t] = -row.dy[t];
        binning.Angular(row.u.data(), row.v.data(), rest, row.x.data(), row.y.data(), back.data());
      }
    }
    if (tangent) {
      Rotate(row, rest, &c[i], &s[i], 0, false, row.u.data(), row.v.data());
      binning.Angular(row.u.data(), row.v.data(), rest, row.x.data(), row.y.data(), row.own.data());
      Rotate(row, rest, &c[i + 1], &s[i + 1], 1, true, row.u.data(), row.v.data());
      binning.Angular(row.u.data(), row.v.data(), rest, row.x.data(), row.y.data(),
                      row.other.data());
    }
    int* ci = counts.data() + static_cast<std::ptrdiff_t>(i) * bins;
    for (int t = 0; t < rest; ++t) {
      const int rb = row.radial[t];
      if (rb < 0) continue;
      const int j = i + 1 + t;
      int* cj = counts.data() + static_cast<std::ptrdiff_t>(j) * bins;
      if (image) {
        ++ci[rb * na + row.image[t]];
        ++cj[rb * na + back[t]];
      }
      if (tangent) {
        ++ci[tangent_offset + rb * na + row.own[t]];
        ++cj[tangent_offset + rb * na + row.other[t]];
      }
      ++counted[i];
      ++counted[j];
    }
  }
  Eigen::MatrixXd hist = Eigen::MatrixXd::Zero(n, bins);
  for (int i = 0; i < n; ++i) {
    Normalize(counts.data() + static_cast<std::ptrdiff_t>(i) * bins, bins,
              image && tangent ? 2 * counted[i] : counted[i], &hist, i);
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

// out[i] = Σ_c x[bin[c]][i] y_c / (x[bin[c]][i] + y_c) over the `count`
// non-empty bins (y_c > 0) of one histogram, for the `rows` histograms
// stored bin by bin in x (bin k's values at x + k rows); summed in bin
// order, one running sum per histogram.
__attribute__((target_clones("avx512f", "avx2", "default"))) void BinCrossSums(
    const float* x, int rows, const int* bin, const float* y, int count, float* out) {
  for (int i = 0; i < rows; ++i) out[i] = 0;
  for (int c = 0; c < count; ++c) {
    const float* xk = x + static_cast<std::ptrdiff_t>(bin[c]) * rows;
    const float yc = y[c];
    for (int i = 0; i < rows; ++i) out[i] += xk[i] * yc / (xk[i] + yc);
  }
}

}  // namespace

namespace {

// `count` rounded up to a multiple of kLanes.
int PaddedStride(Eigen::Index count) {
  return static_cast<int>((count + kLanes - 1) / kLanes) * kLanes;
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
  const Eigen::Index na = a.rows(), nb = b.rows(), bins = a.cols();
  const Eigen::VectorXd sa = a.rowwise().sum(), sb = b.rowwise().sum();
  // (x - y)² / (x + y) = (x + y) - 4xy / (x + y), so
  // cost = 1/2 (Σx + Σy) - 2 Σ xy / (x + y); bins where x + y = 0 add 0,
  // and so do bins where y = 0: for each of b's histograms only its
  // non-empty bins are visited (about half of them on a contour), each
  // against all of a's histograms at once (a stored bin by bin).
  const int rows = PaddedStride(na);
  std::vector<float> by_bin(static_cast<std::size_t>(bins) * rows, 0.0f);
  for (Eigen::Index k = 0; k < bins; ++k) {
    for (Eigen::Index i = 0; i < na; ++i) by_bin[k * rows + i] = static_cast<float>(a(i, k));
  }
  std::vector<int> nonzero(bins);
  std::vector<float> value(bins), cross(rows);
  Eigen::MatrixXd cost(na, nb);
  for (Eigen::Index j = 0; j < nb; ++j) {
    int count = 0;
    for (Eigen::Index k = 0; k < bins; ++k) {
      const float y = static_cast<float>(b(j, k));
      if (y > 0) nonzero[count] = static_cast<int>(k), value[count] = y, ++count;
    }
    BinCrossSums(by_bin.data(), rows, nonzero.data(), value.data(), count, cross.data());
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
