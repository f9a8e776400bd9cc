#include "cmotion/pipeline/repair/hold.h"

namespace cmotion::repair {

void FillByHold(const ClipFrame& from, GapResult* result) {
  for (int k = 0; k < result->gap.length(); ++k) {
    result->frames.push_back(from.image.clone());
    result->masks.push_back(from.mask > 127);
  }
}

}  // namespace cmotion::repair
