// A clip given to the module as arrays, put where the library's ClipSource
// reads clips: a temporary frame folder (frame_NNNN.png; a frame given as
// None is absent), removed when this goes. PNG is lossless, so the library
// sees the very pixels given.
#pragma once

#include <filesystem>
#include <string>

#include <pybind11/pybind11.h>

namespace cmotion::py_module {

namespace py = pybind11;

class StagedClip {
 public:
  /// `frames`: a path (used as it is) or images (an N×H×W×C array, or a
  /// list with None for an absent frame), written as frame_NNNN.png;
  /// `masks` likewise (None: none) as mask_NNNN.png in a folder of their own.
  StagedClip(const py::handle& frames, const py::handle& masks);
  ~StagedClip();
  StagedClip(const StagedClip&) = delete;
  StagedClip& operator=(const StagedClip&) = delete;

  /// The clip's path (a folder or a video), and the masks' folder (empty: none).
  const std::string& clip() const { return clip_; }
  const std::string& masks() const { return masks_; }
  /// What run.json names: the path given, or "(arrays)".
  const std::string& clip_name() const { return clip_name_; }
  const std::string& masks_name() const { return masks_name_; }

 private:
  std::filesystem::path temporary_;
  std::string clip_, masks_, clip_name_, masks_name_;
};

}  // namespace cmotion::py_module
