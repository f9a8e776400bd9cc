// numpy arrays to and from OpenCV images for the Python module: images are
// H×W (masks, grey) or H×W×C uint8 (BGR, BGRA as OpenCV reads them); a clip
// is N×H×W or N×H×W×C.
#pragma once

#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <opencv2/core.hpp>

namespace cmotion::py_module {

namespace py = pybind11;

/// A uint8 image array (H×W, H×W×1, ×3 or ×4) as a cv::Mat sharing its
/// memory when it is C-contiguous (a copy otherwise); `array` must outlive
/// the result. Throws InputError naming `what` for another shape or type.
cv::Mat ImageFromArray(const py::handle& array, const std::string& what);

/// A mask: a uint8 H×W array (foreground > 127) or a bool array, as
/// CV_8UC1 0/255 (a copy). Throws InputError naming `what`.
cv::Mat MaskFromArray(const py::handle& array, const std::string& what);

/// Each of a sequence of images (an N×H×W[×C] array, or a list of H×W[×C]
/// arrays); `masks` reads each as MaskFromArray does.
std::vector<cv::Mat> ImagesFromSequence(const py::handle& sequence, const std::string& what,
                                        bool masks);

/// A copy of `image` (CV_8UC1/3/4) as an H×W or H×W×C uint8 array.
py::array_t<std::uint8_t> ArrayFromImage(const cv::Mat& image);

/// An N×H×W[×C] uint8 array filled frame by frame: Set(k, image) copies
/// `image` (all of one size and type) into slot k.
class ClipArray {
 public:
  ClipArray(int frames, cv::Size size, int channels);
  /// Copies `image` into frame k; safe without the GIL (the array is held).
  void Set(int k, const cv::Mat& image);
  py::array_t<std::uint8_t> array() const { return array_; }

 private:
  py::array_t<std::uint8_t> array_;
  std::uint8_t* data_;
  std::size_t frame_bytes_;
  cv::Size size_;
  int channels_;
};

/// `images` (all of one size and type, may be empty) as one N×H×W[×C] array;
/// each is released once copied.
py::array_t<std::uint8_t> ArrayFromImages(std::vector<cv::Mat>* images);

}  // namespace cmotion::py_module
