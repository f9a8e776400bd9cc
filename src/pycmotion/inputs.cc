#include "inputs.h"

#include "arrays.h"
#include "cmotion/io/image_io.h"

namespace cmotion::py_module {

bool IsPath(const py::handle& value) {
  return py::isinstance<py::str>(value) || py::hasattr(value, "__fspath__");
}

std::string PathText(const py::handle& value) {
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  return py::str(value.attr("__fspath__")());
}

cv::Mat MaskArg(const py::handle& value, const std::string& what) {
  if (IsPath(value)) return ReadMask(PathText(value));
  return MaskFromArray(value, what);
}

cv::Mat ImageArg(const py::handle& value, const std::string& what) {
  if (IsPath(value)) return ReadImage(PathText(value));
  return ImageFromArray(value, what).clone();
}

py::array_t<double> PointsArray(const Eigen::Matrix2Xd& points) {
  py::array_t<double> a(std::vector<py::ssize_t>{points.cols(), 2});
  auto at = a.mutable_unchecked<2>();
  for (Eigen::Index i = 0; i < points.cols(); ++i) at(i, 0) = points(0, i), at(i, 1) = points(1, i);
  return a;
}

py::array_t<double> MatrixArray(const Eigen::MatrixXd& matrix) {
  py::array_t<double> a(std::vector<py::ssize_t>{matrix.rows(), matrix.cols()});
  auto at = a.mutable_unchecked<2>();
  for (Eigen::Index r = 0; r < matrix.rows(); ++r)
    for (Eigen::Index c = 0; c < matrix.cols(); ++c) at(r, c) = matrix(r, c);
  return a;
}

}  // namespace cmotion::py_module
