// The flags of `cmotion animate`: declared on the command line, then made
// into AnimateOptions.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "cmotion/exe/reference_input.h"
#include "cmotion/pipeline/animate.h"

namespace cmotion {

/// What `cmotion animate` is given: the inputs and outputs, the run's
/// options as parsed, and the flags that name a choice of them.
struct AnimateFlags {
  std::string image, mask, bbox, save_mask, reference, output;
  ReferenceFlags reference_flags;
  double fps = 10;
  bool quiet = false, force = false;
  AnimateOptions options;
  std::string background = "inpaint", synthesis = "lever", chain = "anchored", canvas = "photo",
              perspective = "auto", start = "0";
  bool manifold = false, no_segment_scale = false, no_carve = false, no_fill_holes = false,
       carve_absolute = false, no_loop = false;
};

/// Declares every flag of `cmotion animate` on `app`, writing into `flags`.
void AddAnimateFlags(CLI::App& app, AnimateFlags* flags);

/// After parsing: the run's options. Throws InputError naming a flag whose
/// value is not one it takes.
AnimateOptions AnimateOptionsFromFlags(const AnimateFlags& flags);

}  // namespace cmotion
