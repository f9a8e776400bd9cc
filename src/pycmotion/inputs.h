// The Python module's inputs that may be a path or an array: a mask or an
// image given as a numpy array, or as a file the CLI would read.
#pragma once

#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace cmotion::py_module {

namespace py = pybind11;

/// Whether `value` is a str or a path-like object (pathlib.Path).
bool IsPath(const py::handle& value);
/// Its text.
std::string PathText(const py::handle& value);

/// A mask (CV_8UC1 0/255): a path read as the CLI reads --mask (ReadMask),
/// or an array (MaskFromArray). InputError names `what`.
cv::Mat MaskArg(const py::handle& value, const std::string& what);
/// An image (CV_8UC3/4): a path read as the CLI reads --image, or an array.
cv::Mat ImageArg(const py::handle& value, const std::string& what);

/// A 2 by n block of points as an n×2 float64 array.
py::array_t<double> PointsArray(const Eigen::Matrix2Xd& points);
/// An Eigen matrix as a rows×cols float64 array.
py::array_t<double> MatrixArray(const Eigen::MatrixXd& matrix);

}  // namespace cmotion::py_module
