#include "arrays.h"

#include <cstring>

#include "cmotion/core/check.h"
#include "cmotion/core/error.h"

namespace cmotion::py_module {
namespace {

std::string ShapeText(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t d = 0; d < a.ndim(); ++d) s += (d ? ", " : "") + std::to_string(a.shape(d));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

}  // namespace

cv::Mat ImageFromArray(const py::handle& handle, const std::string& what) {
  if (!py::isinstance<py::array>(handle))
    throw InputError(what,
                     "expected a numpy array, got " + std::string(py::str(handle.get_type())));
  const py::array a = py::reinterpret_borrow<py::array>(handle);
  if (!a.dtype().is(py::dtype::of<std::uint8_t>()))
    throw InputError(what, "expected uint8 values, got " + std::string(py::str(a.dtype())));
  const int channels = a.ndim() == 2 ? 1 : a.ndim() == 3 ? static_cast<int>(a.shape(2)) : 0;
  if (channels != 1 && channels != 3 && channels != 4)
    throw InputError(what, "expected an H×W, H×W×3 or H×W×4 image, got shape " + ShapeText(a));
  const int rows = static_cast<int>(a.shape(0)), cols = static_cast<int>(a.shape(1));
  if (rows < 1 || cols < 1) throw InputError(what, "is empty");
  const py::array_t<std::uint8_t, py::array::c_style> c =
      py::array_t<std::uint8_t, py::array::c_style>::ensure(a);
  const cv::Mat view(rows, cols, CV_8UC(channels), const_cast<std::uint8_t*>(c.data()));
  // A copy made by ensure() dies with `c`: keep only views of the caller's array.
  return c.ptr() == a.ptr() ? view : view.clone();
}

cv::Mat MaskFromArray(const py::handle& handle, const std::string& what) {
  cv::Mat grey;
  if (py::isinstance<py::array>(handle) &&
      py::reinterpret_borrow<py::array>(handle).dtype().is(py::dtype::of<bool>())) {
    grey = ImageFromArray(py::reinterpret_borrow<py::array>(handle).attr("view")("uint8"), what);
  } else {
    grey = ImageFromArray(handle, what);
  }
  if (grey.channels() != 1) throw InputError(what, "a mask must be H×W (one channel)");
  cv::Mat mask;
  if (grey.ptr() != nullptr && cv::countNonZero(grey > 1) == 0)
    mask = grey * 255;  // a 0/1 or boolean mask
  else
    mask = grey > 127;
  return mask;
}

std::vector<cv::Mat> ImagesFromSequence(const py::handle& sequence, const std::string& what,
                                        bool masks) {
  std::vector<cv::Mat> out;
  if (py::isinstance<py::array>(sequence)) {
    const py::array a = py::reinterpret_borrow<py::array>(sequence);
    if (a.ndim() < 3) throw InputError(what, "expected N images, got shape " + ShapeText(a));
    for (py::ssize_t k = 0; k < a.shape(0); ++k) {
      const py::object item = a[py::int_(k)];
      out.push_back(masks ? MaskFromArray(item, what) : ImageFromArray(item, what).clone());
    }
    return out;
  }
  if (!py::isinstance<py::sequence>(sequence) || py::isinstance<py::str>(sequence))
    throw InputError(what, "expected an array or a list of arrays");
  int k = 0;
  for (const py::handle item : sequence) {
    const std::string where = what + "[" + std::to_string(k++) + "]";
    out.push_back(masks ? MaskFromArray(item, where) : ImageFromArray(item, where).clone());
  }
  return out;
}

py::array_t<std::uint8_t> ArrayFromImage(const cv::Mat& image) {
  CMOTION_CHECK(image.depth() == CV_8U && !image.empty());
  std::vector<py::ssize_t> shape = {image.rows, image.cols};
  if (image.channels() > 1) shape.push_back(image.channels());
  py::array_t<std::uint8_t> a(shape);
  const cv::Mat target(image.rows, image.cols, image.type(), a.mutable_data());
  image.copyTo(target);
  return a;
}

ClipArray::ClipArray(int frames, cv::Size size, int channels) : size_(size), channels_(channels) {
  std::vector<py::ssize_t> shape = {frames, size.height, size.width};
  if (channels > 1) shape.push_back(channels);
  array_ = py::array_t<std::uint8_t>(shape);
  data_ = array_.mutable_data();
  frame_bytes_ = static_cast<std::size_t>(size.area()) * channels;
}

void ClipArray::Set(int k, const cv::Mat& image) {
  CMOTION_CHECK(image.size() == size_ && image.channels() == channels_ && image.depth() == CV_8U);
  const cv::Mat target(size_, CV_8UC(channels_), data_ + k * frame_bytes_);
  image.copyTo(target);
}

py::array_t<std::uint8_t> ArrayFromImages(std::vector<cv::Mat>* images) {
  if (images->empty()) return py::array_t<std::uint8_t>(std::vector<py::ssize_t>{0, 0, 0});
  ClipArray clip(static_cast<int>(images->size()), images->front().size(),
                 images->front().channels());
  for (std::size_t k = 0; k < images->size(); ++k) {
    clip.Set(static_cast<int>(k), (*images)[k]);
    (*images)[k].release();
  }
  return clip.array();
}

}  // namespace cmotion::py_module
