// Frame folders: `frame_NNNN.png` and `mask_NNNN.png`, where the number is
// the 0-based frame index (a missing number is a missing frame). Images with
// other names are taken in natural sort order and numbered 0, 1, 2, ...
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "cmotion/io/cropped_masks.h"

namespace cmotion {

/// One frame of a folder. `image` or `mask` may be empty (absent).
struct FrameEntry {
  int index = 0;
  std::filesystem::path image;
  std::filesystem::path mask;
};

/// Lists `folder`, sorted by index. Throws InputError when the folder is
/// missing, is not a folder, or holds no image.
std::vector<FrameEntry> ListFrameFolder(const std::filesystem::path& folder);

/// Natural order: "a2" < "a10"; digit runs compare by value.
bool NaturalLess(const std::string& a, const std::string& b);

/// "frame_0007.png" style names.
std::string FrameName(int index);
std::string MaskName(int index);

/// True for file names with an image extension cmotion reads.
bool HasImageExtension(const std::filesystem::path& path);

/// A frame folder's masks in index order: mask_NNNN where present, else the
/// alpha (or grey level) of the frame image, else the other-named images
/// themselves taken as masks. With `with_images`, also the colour frames
/// beside them (CV_8UC3 or CV_8UC4), each file decoded once: every frame's
/// frame_NNNN image when it has a mask of its own, or its image with alpha
/// when that is the mask; none at all when a frame has no colours (a folder
/// of masks alone, or grey images taken as masks). Throws InputError on an
/// unreadable file, a mask that is none (CheckLooksLikeMask without its
/// coverage: a photo, a colour frame), masks of different sizes, or an image of another size
/// than its mask.
/// ColourFrames::kLater: where every frame has a mask file and an image
/// file of its own, the images are not decoded but named (`image_files`),
/// to be read when they are needed (ReadImageOfSize); otherwise as kNow.
enum class ColourFrames { kNone, kNow, kLater };
struct MaskSequence {
  std::vector<int> indices;
  std::vector<cv::Mat> masks;                      // CV_8UC1, 0/255
  std::vector<cv::Mat> images;                     // with_images: one per mask, or none
  std::vector<std::filesystem::path> image_files;  // ColourFrames::kLater
};
MaskSequence ReadMaskFolder(const std::filesystem::path& folder, bool with_images = false);
/// The same on up to ThreadCount(threads) threads. With `cropped`, the
/// masks go there, each cropped to its box as it is decoded, and the
/// sequence's `masks` stay empty.
MaskSequence ReadMaskFolder(const std::filesystem::path& folder, ColourFrames colours,
                            int threads = 0, CroppedMasks* cropped = nullptr);

/// An image file of `size` (as its mask), CV_8UC3 or CV_8UC4; InputError
/// naming the file when it cannot be read or is of another size.
cv::Mat ReadImageOfSize(const std::filesystem::path& path, cv::Size size);

}  // namespace cmotion
