// What `cmotion animate` makes of its flags, its photo's mask and its
// result, for the module: the flags parsed into AnimateOptions (the same
// declarations, defaults and checks), the photo's person found as the
// command finds it, and run.json built as the command builds it. (Today's
// command keeps these inside RunAnimate; once the library holds animate's
// report, this file gives way to it.)
#pragma once

#include <string>
#include <vector>

#include <pybind11/pybind11.h>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "cmotion/exe/reference_input.h"
#include "cmotion/pipeline/animate.h"

namespace cmotion::py_module {

namespace py = pybind11;

struct AnimateRequest {
  AnimateOptions options;
  ReferenceFlags reference;
  std::string bbox;
  /// The flags' words as run.json records them.
  std::string background = "inpaint", synthesis = "lever", chain = "anchored";
  std::string canvas = "photo", perspective = "auto";
};

/// `given`'s keywords but `skip` parsed as animate's flags; InputError
/// names the flag at fault as the command line does.
AnimateRequest ParseAnimateFlags(const py::dict& given, const std::vector<std::string>& skip);

/// The photo's person: `mask` when given, else the box `bbox` cut out by
/// GrabCut, else the image's alpha, else found by the detectors. `how`
/// receives run.json's "person".
cv::Mat PhotoPersonMask(const cv::Mat& image, const std::string& image_name, const cv::Mat& mask,
                        const std::string& bbox, nlohmann::json* how);

/// What run.json holds besides the animation's own figures.
struct AnimateRunInputs {
  std::string image, mask, reference;
  nlohmann::json person, reference_source;
  int reference_frames = 0;
  double colours = 0;
  int written = 0;
  double total_seconds = 0;
};

/// run.json as `cmotion animate` writes it.
nlohmann::json AnimateRunJson(const AnimateRequest& request, const AnimateResult& result,
                              const AnimateRunInputs& inputs);

}  // namespace cmotion::py_module
