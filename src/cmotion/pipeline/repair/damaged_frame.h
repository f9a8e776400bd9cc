// The damaged frame's composition: a frame named or found missing but
// present (not blank) is replaced around the person only, kept as it is
// elsewhere (its light, grain and anyone else in it).
#pragma once

#include <opencv2/core.hpp>

#include "cmotion/pipeline/repair/gap.h"

namespace cmotion::repair {

/// What the good frames beside a gap show besides the person (anyone else,
/// a moved object): their foreground against `background` outside the
/// person's own mask, widened by a quarter of the person's height. A damaged
/// frame keeps what lies there; anything else it shows that the frames
/// beside it do not (a spliced-in copy of the person) is replaced.
cv::Mat BesidesThePerson(const GapContext& c, const cv::Mat& background);

/// A damaged frame (present, not blank) repaired around the person only:
/// the repaired frame inside the person's region (the repaired mask, the
/// frame's own foreground against `background` that touches it, and any of
/// its foreground that `besides` (BesidesThePerson) does not explain,
/// widened by a few pixels and feathered), the frame as it is elsewhere.
cv::Mat KeepAroundPerson(const cv::Mat& damaged, const cv::Mat& repaired,
                         const cv::Mat& repaired_mask, const cv::Mat& background,
                         const cv::Mat& besides);

}  // namespace cmotion::repair
