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

/// ReadMask for a person's mask a user gives (--mask, a reference's masks):
/// throws InputError naming `path`, saying what a mask must be, when it is
/// none (CheckLooksLikeMask, `coverage` too).
cv::Mat ReadPersonMask(const std::filesystem::path& path, bool coverage = true);

/// Throws InputError naming `path` unless `image` (8-bit; its alpha when it
/// has one) looks like a person's mask: not a colour picture, mostly black
/// and white (at least 90% of its pixels within 32 of 0 or 255), and, with
/// `coverage`, the person not most of the picture (at most 85% of it: more
/// is an inverted mask, or a photo).
void CheckLooksLikeMask(const cv::Mat& image, const std::filesystem::path& path,
                        bool coverage = true);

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

/// WritePng for a picture that stands alone (not in an output folder, whose
/// marker vouches for its files): it carries cmotion's mark (WithPngMark),
/// so that a later run may replace it.
void WriteMarkedPng(const std::filesystem::path& path, const cv::Mat& image);

}  // namespace cmotion
