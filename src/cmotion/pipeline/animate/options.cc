#include "cmotion/pipeline/animate/options.h"

#include <cmath>

#include "cmotion/core/check.h"

namespace cmotion {

void AnimateOptions::Check() const {
  CMOTION_CHECK(points >= 8 && points <= 5000) << "AnimateOptions.points";
  CMOTION_CHECK_GE(start, -1) << "AnimateOptions.start";
  CMOTION_CHECK(supersample >= 1 && supersample <= 8) << "AnimateOptions.supersample";
  CMOTION_CHECK_GE(reference_colour_weight, 0) << "AnimateOptions.reference_colour_weight";
  CMOTION_CHECK_GE(carve_margin, 0) << "AnimateOptions.carve_margin";
  CMOTION_CHECK(carve_width_gain >= 0 && carve_width_gain <= 10)
      << "AnimateOptions.carve_width_gain";
  perspective_options.Check();
  CMOTION_CHECK(times.empty() || times[0] == 0) << "AnimateOptions.times starts at 0";
  CMOTION_CHECK(speed > 0 && speed <= 100) << "AnimateOptions.speed";
  CMOTION_CHECK(travel >= 0 && travel <= 10) << "AnimateOptions.travel";
  CMOTION_CHECK(frames >= 0) << "AnimateOptions.frames";
  for (double t : times) CMOTION_CHECK(std::isfinite(t)) << "AnimateOptions.times";
}

}  // namespace cmotion
