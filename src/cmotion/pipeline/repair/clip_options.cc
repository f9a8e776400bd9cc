#include "cmotion/pipeline/repair/clip_options.h"

#include "cmotion/core/check.h"

namespace cmotion {

void ClipRepairOptions::Check() const {
  repair.Check();
  CMOTION_CHECK(blank_level >= 0 && blank_spread >= 0) << "ClipRepairOptions blank";
  CMOTION_CHECK(min_area_fraction >= 0 && area_jump > 1 && shape_factor > 0)
      << "ClipRepairOptions auto thresholds";
  CMOTION_CHECK_GE(background_samples, 1) << "ClipRepairOptions.background_samples";
}

}  // namespace cmotion
