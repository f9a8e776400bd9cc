// Carving the moved photo by the reference silhouette (docs/paper-map.md,
// "Topology: carving by the reference silhouette").
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "cmotion/contour/contour.h"
#include "cmotion/core/types.h"

namespace cmotion {

/// Cuts that reach farther than this many pixels into the render are gaps
/// between parts; shallower ones are where the carried silhouette falls
/// short of the render's own edge.
constexpr int kCarveEdgeBand = 3;

/// The reference silhouette `ref_mask` carried into the synthesized frame:
/// a TPS from the synthesized contour points `synthesized` to their
/// reference partners `partners` maps each pixel of `box` (on a grid of
/// `step` pixels, bilinear between) to the reference, where the mask is
/// read. Returns a CV_8UC1 mask of `size` (0 outside the box).
cv::Mat CarryReferenceMask(const cv::Mat& ref_mask, const Points2& synthesized,
                           const Points2& partners, const cv::Rect& box, cv::Size size, int step);

/// How much farther each side of the photo's limbs reaches from their axes
/// than its partners' on the reference at rest, scaled to the photo (< 0:
/// the photo is slimmer): the median of (w_photo - ratio w_reference) / 2
/// over the photo's points narrower than a sixth of its height (the limbs,
/// whose edges the carving's gaps run along), w the widths along the inward
/// normals (InwardWidths). `partner(i)`: photo point i's partner on
/// `reference` as a fractional sample index.
double SideWidthDifference(const Contour& photo, const cv::Mat& photo_mask,
                           const Contour& reference, const cv::Mat& reference_mask,
                           const Eigen::VectorXd& partner, double ratio);

/// What the carving keeps (CV_8UC1 0/255, `carried`'s size, 0 outside
/// `roi`) of the render with coverage `alpha` (CV_8UC1), from the reference
/// silhouette carried into the frame (`carried`, 0/255), both read inside
/// `roi` only: the carried silhouette grown by `outer` px; where `inner` is
/// larger, by `inner` px (gaps narrowed), and where it is smaller, the cuts
/// that reach farther than `band` px into the render are widened by
/// outer - inner px, so that the gaps between parts are as wide as the
/// photo's slimmer or stouter parts leave them. Only gaps are widened: where
/// the carried silhouette merely falls short of the render's own edge, the
/// edge is cut to `outer` px from it, not hollowed out.
cv::Mat CarveKeep(const cv::Mat& carried, const cv::Mat& alpha, const cv::Rect& roi, double outer,
                  double inner, int band = kCarveEdgeBand);

/// `keep` (CarveKeep's) with the cuts undone that part the render into
/// more pieces than the carried reference silhouette has (at least one):
/// a cut region of the render that touches two pieces of what is kept is
/// put back. Pieces smaller than a 200th of the render's area (and 12 px)
/// are not counted. Read and written inside `roi` only.
cv::Mat KeepInOnePiece(cv::Mat keep, const cv::Mat& carried, const cv::Mat& alpha,
                       const cv::Rect& roi);

/// The holes of the render with coverage `alpha` (CV_8UC1; covered: over
/// 127) that the carried reference silhouette `carried` (0/255) covers:
/// pieces of the uncovered inside `roi` (4-connected) that do not reach its
/// edge, at most a tenth of the covered area, at least half of whose
/// pixels the carried silhouette covers. Where the photo's legs stand apart
/// and the reference's come together, the mesh leaves the photo's gap
/// between them enclosed, which the reference does not have. Returns 255
/// there (`alpha`'s size, 0 elsewhere), or an empty Mat if there are none.
cv::Mat HolesTheReferenceCovers(const cv::Mat& alpha, const cv::Mat& carried, const cv::Rect& roi);

}  // namespace cmotion
