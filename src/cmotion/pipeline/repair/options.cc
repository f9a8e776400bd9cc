#include "cmotion/pipeline/repair/options.h"

#include "cmotion/core/check.h"

namespace cmotion {

void RepairOptions::Check() const {
  CMOTION_CHECK(points >= 8 && points <= 5000) << "RepairOptions.points";
  CMOTION_CHECK(context >= 0 && context <= 100) << "RepairOptions.context";
  CMOTION_CHECK(min_rate > 0 && max_rate >= min_rate) << "RepairOptions rates";
  CMOTION_CHECK(max_cost > 0) << "RepairOptions.max_cost";
  CMOTION_CHECK(own_motion_from >= 0 && own_min_frames >= 2) << "RepairOptions own motion";
}

}  // namespace cmotion
