#include "cmotion/pipeline/animate/synthesis.h"

#include <algorithm>

#include "cmotion/contour/contour.h"
#include "cmotion/match/correspondence.h"

namespace cmotion {

PhotoOnReference MatchPhoto(const PreparedPhoto& photo, const DescribedReference& reference,
                            const AnimateOptions& options) {
  const Correspondence photo_to_ref =
      Correspond(photo.described, reference.described[0], CorrespondenceOptions{});
  const Contour& m0 = reference.contours[0];
  const double perimeter0 = Perimeter(m0);
  const int n_ref = static_cast<int>(m0.cols());
  PhotoOnReference match;
  match.partner = photo_to_ref.target_arc / perimeter0 * n_ref;
  match.ratio = ContourHeight(photo.contour) / std::max(1.0, ContourHeight(m0));
  match.synthesizer = std::make_unique<const ShapeSynthesizer>(photo.contour, match.partner, n_ref,
                                                               match.ratio, options.synthesis);
  return match;
}

Points2 SynthesizeFrame(const PhotoOnReference& match, const Timeline& timeline, int t) {
  return match.synthesizer->Synthesize(timeline.trajectories[0], timeline.trajectories[t],
                                       timeline.root[t] - timeline.root[0]);
}

}  // namespace cmotion
