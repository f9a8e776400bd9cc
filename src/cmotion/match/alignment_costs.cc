#include "cmotion/match/alignment_costs.h"

#include <algorithm>

#include "cmotion/contour/contour.h"

namespace cmotion {

AlignmentCosts::AlignmentCosts(const DescribedContour& da, const DescribedContour& db,
                               const Eigen::MatrixXd& cost, const CorrespondenceOptions& options,
                               bool use_appearance)
    : cost_(cost),
      options_(options),
      use_appearance_(use_appearance),
      u_(options.density),
      nb_(static_cast<int>(db.points.cols())),
      m_(u_ * nb_) {
  const Contour& b = db.points;
  const Eigen::VectorXd arc_b = ArcLengths(b);
  const double perimeter = Perimeter(b);
  dense_.resize(2, m_);
  for (int k = 0; k < m_; ++k) dense_.col(k) = PointAtArc(b, arc_b, perimeter * k / m_);
  if (!options.interpolate_costs && u_ > 1) DescribeBetweenSamples(da, db);
  // Local turning angles of a's points and of the dense positions, at the
  // same arc spans.
  if (options.turning_weight > 0) {
    turn_a_ = TurningAngles(da.points, 1, kTurnScales);
    turn_b_ = TurningAngles(dense_, u_, kTurnScales);
  }
  if (use_appearance) InterpolateColours(da, db);
  features_ = static_cast<int>(colour_b_.cols());
}

// The shape contexts of the dense positions between b's samples, with
// tangents over the same arc length as at b's samples.
void AlignmentCosts::DescribeBetweenSamples(const DescribedContour& da,
                                            const DescribedContour& db) {
  const Points2 dense_tangent = ChordTangents(dense_, options_.shape_context.tangent_span * u_);
  Points2 between(2, (u_ - 1) * nb_), between_tangent(2, (u_ - 1) * nb_);
  for (int j = 0; j < nb_; ++j) {
    for (int f = 1; f < u_; ++f) {
      const int k = u_ * j + f, c = j * (u_ - 1) + f - 1;
      between.col(c) = dense_.col(k);
      between_tangent.col(c) = dense_tangent.col(k);
    }
  }
  between_chi_.emplace(
      da.histograms, ShapeContextsAt(between, between_tangent, db.points, options_.shape_context));
}

void AlignmentCosts::InterpolateColours(const DescribedContour& da, const DescribedContour& db) {
  colour_a_ = da.appearance;
  colour_b_.resize(m_, db.appearance.cols());
  for (int k = 0; k < m_; ++k) {
    const int j = k / u_;
    const double w = static_cast<double>(k - j * u_) / u_;
    colour_b_.row(k) =
        (1 - w) * db.appearance.row(j) + w * db.appearance.row(CyclicIndex(j + 1, nb_));
  }
}

void AlignmentCosts::KeepBand(const std::vector<int>& centre, int half_width) {
  const int na = static_cast<int>(centre.size());
  cache_width_ = std::min(m_, 2 * half_width + 1);
  cache_lo_.resize(na);
  for (int i = 0; i < na; ++i) cache_lo_[i] = cache_width_ == m_ ? 0 : centre[i] - half_width;
  cell_cost_.assign(static_cast<std::size_t>(na) * cache_width_, kNotComputed);
}

}  // namespace cmotion
