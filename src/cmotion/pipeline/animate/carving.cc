#include "cmotion/pipeline/animate/carving.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "cmotion/contour/contour.h"
#include "cmotion/core/check.h"
#include "cmotion/pipeline/animate/holes.h"
#include "cmotion/pipeline/carve.h"

namespace cmotion {
namespace {

// Where the sides of the carved gaps lie, from the two bodies' widths: a
// slimmer photo's gaps are widened (by at most 5% of its height); a
// stouter one's are not narrowed, which closes the narrow gaps between a
// stout photo's legs mid-stride that its truth still shows.
double InnerMargin(const PreparedPhoto& photo, const DescribedReference& from_start,
                   const cv::Mat& start_mask, const PhotoOnReference& match,
                   const AnimateOptions& options) {
  const double height_limit = 0.05 * ContourHeight(photo.contour);
  return options.carve_margin +
         std::clamp(options.carve_width_gain *
                        SideWidthDifference(photo.contour, photo.mask, from_start.contours[0],
                                            start_mask, match.partner, match.ratio),
                    -height_limit, 0.0);
}

}  // namespace

cv::Mat BlurInside(const cv::Mat& image, const cv::Rect& box, double sigma) {
  CMOTION_CHECK(sigma > 0 && sigma <= 2);
  constexpr int kReach = 8;
  const cv::Rect grown =
      cv::Rect(box.x - kReach, box.y - kReach, box.width + 2 * kReach, box.height + 2 * kReach) &
      cv::Rect(0, 0, image.cols, image.rows);
  cv::Mat blurred;
  cv::GaussianBlur(image(grown).clone(), blurred, cv::Size(0, 0), sigma);
  return blurred(box - grown.tl()).clone();
}

Carver::Carver(const CroppedMasks& reference, const DescribedReference& from_start,
               const PreparedPhoto& photo, const PhotoOnReference& match, const Timeline& timeline,
               const PerspectiveTrend& perspective, const AnimateOptions& options)
    : reference_(reference),
      start_(from_start.first),
      photo_(photo),
      match_(match),
      timeline_(timeline),
      perspective_(perspective),
      options_(options) {
  if (!options.carve) return;
  inner_margin_ = InnerMargin(photo, from_start, reference.Full(start_), match, options);
  if (options.carve_from_start) start_excess_ = StartExcess();
}

cv::Mat Carver::Keep(int t, const Points2& targets, const cv::Mat& alpha, cv::Mat* carried_out,
                     cv::Rect* roi_out) const {
  const cv::Rect box = cv::boundingRect(alpha);
  if (box.area() == 0) return {};
  // Where the reference shows background inside the moved photo (legs
  // that touch in the photo and part in the motion, holes), the photo is
  // cut.
  const int pad = static_cast<int>(std::ceil(
                      std::max({static_cast<double>(options_.carve_margin), std::abs(inner_margin_),
                                static_cast<double>(kCarveEdgeBand)}))) +
                  2;
  const cv::Rect roi =
      cv::Rect(box.x - pad, box.y - pad, box.width + 2 * pad, box.height + 2 * pad) &
      cv::Rect(0, 0, alpha.cols, alpha.rows);
  const int nearest = timeline_.nearest[t];
  const cv::Mat carried = CarryReferenceMask(
      reference_.Full(start_ + nearest), targets,
      RestorePerspective(perspective_, nearest,
                         match_.synthesizer->PartnerPoints(timeline_.trajectories[t]).colwise() +
                             (timeline_.untravelled[t] - timeline_.looped_shift[t])),
      roi, alpha.size(), 8);
  cv::Mat keep = CarveKeep(carried, alpha, roi, options_.carve_margin, inner_margin_);
  if (options_.carve_in_one_piece) keep = KeepInOnePiece(std::move(keep), carried, alpha, roi);
  if (carried_out != nullptr) *carried_out = carried;
  if (roi_out != nullptr) *roi_out = roi;
  return keep;
}

// The photo's parts that the reference's start frame already leaves out
// (a stouter body, another pose of the arms, a mask that took some
// background), grown by a few pixels so that no seam opens between them
// and what the carving keeps.
cv::Mat Carver::StartExcess() const {
  const cv::Mat rest = photo_.mask > 127;
  const Points2& ref0 = timeline_.trajectories[0];
  const cv::Mat keep0 = Keep(0, match_.synthesizer->Synthesize(ref0, ref0, {0, 0}), rest);
  if (keep0.empty() || cv::countNonZero(rest & (keep0 < 128)) == 0) return {};
  cv::Mat excess = rest & (keep0 < 128);
  cv::dilate(excess, excess, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(7, 7)));
  return excess;
}

void Carver::Carve(int t, const Points2& targets, const cv::Rect& box,
                   const cv::Mat& carried_excess, cv::Mat* person, cv::Mat* alpha) const {
  if (!options_.carve || box.area() == 0) return;
  cv::Mat keep, carried;
  cv::Rect roi;
  if (t == 0) {
    // The photo's own silhouette: holes (feet that touch enclose one) are
    // not in its outer contour, so not in the mesh.
    keep = BlurInside(photo_.mask, box, 0.5);
  } else if (cv::Mat carved = Keep(t, targets, *alpha, &carried, &roi); !carved.empty()) {
    // What the carving would already cut from the photo at the start stays
    // (the photo is the first frame): carried to this frame.
    if (!carried_excess.empty()) carved = cv::max(carved, carried_excess);
    keep = BlurInside(carved, box, 1.0);
  }
  if (!keep.empty()) {
    cv::Mat alpha_box = (*alpha)(box);
    cv::multiply(alpha_box, keep, alpha_box, 1.0 / 255);
    cv::insertChannel(*alpha, *person, 3);
  }
  // The holes the carried reference covers, in the coverage as it is now
  // (the seams the blur closed included).
  if (options_.carve_fill_holes && !carried.empty()) {
    const cv::Mat holes = HolesTheReferenceCovers(*alpha, carried, roi);
    if (!holes.empty()) FillHoles(holes, box, person, alpha);
  }
}

}  // namespace cmotion
