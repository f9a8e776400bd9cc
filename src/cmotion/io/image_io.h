// Reading and writing images and masks.
#pragma once

#include <filesystem>
#include <string>

#include <opencv2/core.hpp>

namespace cmotion {

/// Reads an image file (PNG, JPEG, ...; 8- or 16-bit; grey, RGB or RGBA).
/// Returns CV_8UC3 (BGR) when the file has no alpha, CV_8UC4 (BGRA) when it
/// has. Throws InputError when the file is missing or cannot be decoded.
cv::Mat ReadImage(const std::filesystem::path& path);

/// Reads a mask: an 8-bit image with foreground > 127 (colour images are
/// converted to grey first, 16-bit ones scaled to 8 bits), or the alpha
/// channel of an RGBA image. Returns CV_8UC1 with values 0 and 255.
cv::Mat ReadMask(const std::filesystem::path& path);

/// The foreground of an image already in memory, by the same rule as
/// ReadMask. `image` is CV_8UC1, CV_8UC3 or CV_8UC4.
cv::Mat MaskFromImage(const cv::Mat& image);

/// `image` as CV_8UC3 BGR: an alpha channel dropped, grey spread to three.
cv::Mat AsBgr(cv::Mat image);

/// `foreground` (CV_8UC4, straight alpha) over `background` (CV_8UC3, same
/// size): CV_8UC3, rounded to nearest.
cv::Mat CompositeOver(const cv::Mat& foreground, const cv::Mat& background);

/// Throws InputError naming `path` unless `mask` has the size `size`, that
/// of `against` ("<path>: is WxH but <against> is WxH").
void CheckSameSize(const cv::Mat& mask, const cv::Size& size, const std::filesystem::path& path,
                   const std::string& against = "its image");
/// The same for an image of size `got`.
void CheckSameSize(const cv::Size& got, const cv::Size& size, const std::filesystem::path& path,
                   const std::string& against = "its image");

/// Encodes `image` to PNG and writes it to `path` through a temporary file
/// renamed into place, so a failure never leaves a partial file.
void WritePng(const std::filesystem::path& path, const cv::Mat& image);

}  // namespace cmotion
