// The flags of the paper's repair method, shared by `cmotion repair` and
// `cmotion measure repair`.
#pragma once

#include <vector>

#include <CLI/CLI.hpp>

#include "cmotion/pipeline/repair.h"

namespace cmotion {

/// What the flags set that RepairOptions holds otherwise.
struct RepairFlags {
  std::vector<double> linear_mix;  // FROM,TO
  bool no_blend = false;
  bool no_own_motion = false;
  bool no_mirror = false;
};

/// Adds --context, --points, --max-cost, --height-weight, --rate-weight,
/// --linear-mix, --no-blend, --no-mirror and --manifold-resample, writing
/// into `options` and `flags`.
void AddRepairFlags(CLI::App& app, RepairOptions* options, RepairFlags* flags);

/// After parsing: the flags into `options`; throws InputError naming a flag
/// whose values do not fit together.
void ApplyRepairFlags(const RepairFlags& flags, RepairOptions* options);

}  // namespace cmotion
