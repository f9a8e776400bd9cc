#include "cmotion/io/image_io.h"

#include <cmath>
#include <fstream>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "cmotion/core/check.h"
#include "cmotion/core/error.h"
#include "cmotion/io/atomic_output.h"
#include "cmotion/io/output_mark.h"

namespace cmotion {
namespace {

cv::Mat DecodeFile(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    throw InputError(path.string(), "no such file");
  }
  if (std::filesystem::is_directory(path, ec)) {
    throw InputError(path.string(), "is a folder, expected an image file");
  }
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw InputError(path.string(), "cannot be opened for reading");
  // Read whole, at once (a character at a time costs as much as a mask's
  // decoding).
  const std::streamoff size = in.tellg();
  if (size <= 0) throw InputError(path.string(), "is empty");
  std::vector<uchar> bytes(static_cast<std::size_t>(size));
  in.seekg(0);
  if (!in.read(reinterpret_cast<char*>(bytes.data()), size)) {
    throw InputError(path.string(), "cannot be read");
  }
  cv::Mat decoded;
  try {
    decoded = cv::imdecode(bytes, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception&) {
    decoded.release();
  }
  if (decoded.empty()) {
    throw InputError(path.string(), "is not a readable image (corrupt or unknown format)");
  }
  return decoded;
}

cv::Mat To8Bit(const cv::Mat& image, const std::filesystem::path& path) {
  switch (image.depth()) {
    case CV_8U:
      return image;
    case CV_16U: {
      cv::Mat out;
      image.convertTo(out, CV_8U, 1.0 / 257.0);
      return out;
    }
    case CV_32F: {
      cv::Mat out;
      image.convertTo(out, CV_8U, 255.0);
      return out;
    }
    default:
      throw InputError(path.string(), "has an unsupported pixel depth");
  }
}

}  // namespace

cv::Mat ReadImage(const std::filesystem::path& path) {
  cv::Mat image = To8Bit(DecodeFile(path), path);
  switch (image.channels()) {
    case 1: {
      cv::Mat bgr;
      cv::cvtColor(image, bgr, cv::COLOR_GRAY2BGR);
      return bgr;
    }
    case 3:
    case 4:
      return image;
    default:
      throw InputError(path.string(),
                       "has " + std::to_string(image.channels()) + " channels, expected 1, 3 or 4");
  }
}

cv::Mat MaskFromImage(const cv::Mat& image) {
  CMOTION_CHECK_EQ(image.depth(), CV_8U);
  cv::Mat grey;
  switch (image.channels()) {
    case 1:
      grey = image;
      break;
    case 3:
      cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
      break;
    case 4:
      cv::extractChannel(image, grey, 3);
      break;
    default:
      CMOTION_CHECK(false) << "unsupported channel count " << image.channels();
  }
  cv::Mat mask;
  cv::threshold(grey, mask, 127, 255, cv::THRESH_BINARY);
  return mask;
}

cv::Mat ReadMask(const std::filesystem::path& path) {
  cv::Mat image = To8Bit(DecodeFile(path), path);
  if (image.channels() != 1 && image.channels() != 3 && image.channels() != 4) {
    throw InputError(path.string(), "has an unsupported channel count");
  }
  return MaskFromImage(image);
}

namespace {

constexpr const char* kWhatAMaskIs =
    "a mask is white (over 127) on the person and black elsewhere, the person no more than "
    "85% of it";

std::string Percent(double share) { return std::to_string(std::lround(100 * share)) + "%"; }

// The share of a colour picture's pixels whose channels differ by more than
// 48 (none for a grey picture saved in colour).
double ColourfulShare(const cv::Mat& bgr) {
  std::vector<cv::Mat> channels;
  cv::split(bgr, channels);
  cv::Mat high = cv::max(cv::max(channels[0], channels[1]), channels[2]);
  cv::Mat low = cv::min(cv::min(channels[0], channels[1]), channels[2]);
  return cv::countNonZero(high - low > 48) / static_cast<double>(bgr.total());
}

}  // namespace

void CheckLooksLikeMask(const cv::Mat& image, const std::filesystem::path& path, bool coverage) {
  CMOTION_CHECK_EQ(image.depth(), CV_8U);
  cv::Mat grey;
  if (image.channels() == 4) {
    cv::extractChannel(image, grey, 3);
  } else if (image.channels() == 3) {
    const double colourful = ColourfulShare(image);
    if (colourful > 0.02) {
      throw InputError(path.string(), "is a colour picture (" + Percent(colourful) +
                                          " of it in colour), not a mask; " + kWhatAMaskIs);
    }
    cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  } else {
    grey = image;
  }
  const double total = static_cast<double>(grey.total());
  const double black_or_white = cv::countNonZero((grey <= 32) | (grey >= 223)) / total;
  if (black_or_white < 0.9) {
    throw InputError(path.string(), "is not a mask: only " + Percent(black_or_white) +
                                        " of its pixels are black or white (a photo?); " +
                                        kWhatAMaskIs);
  }
  const double on = cv::countNonZero(grey > 127) / total;
  if (coverage && on > 0.85) {
    throw InputError(path.string(), "is not a mask: " + Percent(on) +
                                        " of it is foreground (inverted, or a photo?); " +
                                        kWhatAMaskIs);
  }
}

cv::Mat ReadPersonMask(const std::filesystem::path& path, bool coverage) {
  cv::Mat image = To8Bit(DecodeFile(path), path);
  if (image.channels() != 1 && image.channels() != 3 && image.channels() != 4) {
    throw InputError(path.string(), "has an unsupported channel count");
  }
  CheckLooksLikeMask(image, path, coverage);
  return MaskFromImage(image);
}

cv::Mat CompositeOver(const cv::Mat& foreground, const cv::Mat& background) {
  CMOTION_CHECK_EQ(foreground.type(), CV_8UC4);
  CMOTION_CHECK_EQ(background.type(), CV_8UC3);
  CMOTION_CHECK(foreground.size() == background.size());
  cv::Mat out(foreground.size(), CV_8UC3);
  for (int y = 0; y < out.rows; ++y) {
    const cv::Vec4b* f = foreground.ptr<cv::Vec4b>(y);
    const cv::Vec3b* b = background.ptr<cv::Vec3b>(y);
    cv::Vec3b* o = out.ptr<cv::Vec3b>(y);
    for (int x = 0; x < out.cols; ++x) {
      const int a = f[x][3];
      for (int c = 0; c < 3; ++c) {
        o[x][c] = static_cast<uchar>((f[x][c] * a + b[x][c] * (255 - a) + 127) / 255);
      }
    }
  }
  return out;
}

void CheckSameSize(const cv::Mat& mask, const cv::Size& size, const std::filesystem::path& path,
                   const std::string& against) {
  CheckSameSize(mask.size(), size, path, against);
}

void CheckSameSize(const cv::Size& got, const cv::Size& size, const std::filesystem::path& path,
                   const std::string& against) {
  if (got != size) {
    throw InputError(path.string(), "is " + std::to_string(got.width) + "x" +
                                        std::to_string(got.height) + " but " + against + " is " +
                                        std::to_string(size.width) + "x" +
                                        std::to_string(size.height));
  }
}

void WritePng(const std::filesystem::path& path, const cv::Mat& image) {
  std::vector<uchar> bytes;
  if (!cv::imencode(".png", image, bytes)) {
    throw InputError(path.string(), "cannot encode image as PNG");
  }
  WriteFileAtomically(path, bytes.data(), bytes.size());
}

void WriteMarkedPng(const std::filesystem::path& path, const cv::Mat& image) {
  std::vector<uchar> bytes;
  if (!cv::imencode(".png", image, bytes)) {
    throw InputError(path.string(), "cannot encode image as PNG");
  }
  const std::vector<uchar> marked = WithPngMark(bytes);
  WriteFileAtomically(path, marked.data(), marked.size());
}

cv::Mat AsBgr(cv::Mat image) {
  if (image.channels() == 4) cv::cvtColor(image, image, cv::COLOR_BGRA2BGR);
  if (image.channels() == 1) cv::cvtColor(image, image, cv::COLOR_GRAY2BGR);
  return image;
}

}  // namespace cmotion
