#include "cmotion/exe/repair_flags.h"

#include <limits>
#include <sstream>
#include <string>

#include "cmotion/core/error.h"

namespace cmotion {
namespace {

std::string Short(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

}  // namespace

void AddRepairFlags(CLI::App& app, RepairOptions* options, RepairFlags* flags) {
  app.add_option("--context", options->context,
                 "paper: good frames each side of a gap, beyond the two beside it, matched in "
                 "the span search")
      ->capture_default_str()
      ->check(CLI::Range(0, 20));
  app.add_option("--points", options->points, "contour points")
      ->capture_default_str()
      ->check(CLI::Range(8, 5000));
  app.add_option("--max-cost", options->max_cost,
                 "paper: a gap whose best reference span costs more (eq. 16) is filled by linear, "
                 "and run.json says so")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--height-weight", options->height_weight,
                 "paper: weight of the span search's height-change term beside eq. 16 (0: eq. 16 "
                 "alone)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 100.0));
  app.add_option("--rate-weight", options->rate_weight,
                 "paper: cost per octave of a span's rate away from the clip's own pace")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 10.0));
  app.add_option("--linear-mix", flags->linear_mix,
                 "paper: FROM,TO: a best span costing between the two is mixed with linear's "
                 "shapes, the more the costlier; above TO, linear's alone (default " +
                     Short(options->linear_mix_from) + "," + Short(options->linear_mix_to) + ")")
      ->expected(2)
      ->delimiter(',')
      ->check(CLI::Range(0.0, 10.0));
  app.add_option("--own-motion-from", options->own_motion_from,
                 "paper: a gap whose best reference span costs more than this (eq. 16) also "
                 "tries the person's own good frames either side as the reference, and takes the "
                 "cheaper")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 10.0));
  app.add_flag("--no-own-motion", flags->no_own_motion,
               "paper: never fall back to the person's own motion (the given reference only)");
  app.add_flag("--no-blend", flags->no_blend,
               "paper: synthesize forward from the frame before a gap only (no backward "
               "synthesis blended in)");
  app.add_flag("--no-mirror", flags->no_mirror,
               "paper: never use the reference mirrored left to right (by default it is when the "
               "clip's person matches it better so: someone walking the other way)");
  app.add_flag("--manifold-resample", options->animate.resample_on_manifold,
               "paper: resample the span on the contour manifold (default: linearly between the "
               "trajectories' frames, which measured better)");
}

void ApplyRepairFlags(const RepairFlags& flags, RepairOptions* options) {
  if (!flags.linear_mix.empty()) {
    if (flags.linear_mix[1] < flags.linear_mix[0]) {
      throw InputError("--linear-mix", "expected FROM <= TO");
    }
    options->linear_mix_from = flags.linear_mix[0];
    options->linear_mix_to = flags.linear_mix[1];
  }
  options->blend = !flags.no_blend;
  if (flags.no_own_motion) options->own_motion_from = std::numeric_limits<double>::infinity();
  options->allow_mirror = !flags.no_mirror;
}

}  // namespace cmotion
