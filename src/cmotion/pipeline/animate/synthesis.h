// animate's shape synthesis (paper §II.B.1, eq. 10-11): the photo's
// contour S_1 matched onto the reference's start frame M_0, and each
// frame's contour S_t synthesized from the reference's motion.
#pragma once

#include <memory>

#include <Eigen/Core>

#include "cmotion/core/types.h"
#include "cmotion/pipeline/animate/options.h"
#include "cmotion/pipeline/animate/photo.h"
#include "cmotion/pipeline/animate/reference.h"
#include "cmotion/pipeline/animate/timing.h"
#include "cmotion/synth/shape_synthesis.h"

namespace cmotion {

/// The photo on the reference's start frame.
struct PhotoOnReference {
  /// Each photo point's partner on M_0 as a fractional sample index.
  Eigen::VectorXd partner;
  /// The photo's height over M_0's.
  double ratio = 1;
  std::unique_ptr<const ShapeSynthesizer> synthesizer;
};

/// `photo` matched onto `reference`'s first frame (its start).
PhotoOnReference MatchPhoto(const PreparedPhoto& photo, const DescribedReference& reference,
                            const AnimateOptions& options);

/// S_t: output frame `t`'s contour (2 by n, the photo's points).
Points2 SynthesizeFrame(const PhotoOnReference& match, const Timeline& timeline, int t);

}  // namespace cmotion
