#include "cmotion/io/frame_folder.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <map>
#include <regex>

#include "cmotion/core/error.h"
#include "cmotion/core/parallel.h"
#include "cmotion/io/image_io.h"

namespace cmotion {
namespace fs = std::filesystem;

bool NaturalLess(const std::string& a, const std::string& b) {
  std::size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    const bool da = std::isdigit(static_cast<unsigned char>(a[i])) != 0;
    const bool db = std::isdigit(static_cast<unsigned char>(b[j])) != 0;
    if (da && db) {
      std::size_t ie = i, je = j;
      while (ie < a.size() && std::isdigit(static_cast<unsigned char>(a[ie]))) ++ie;
      while (je < b.size() && std::isdigit(static_cast<unsigned char>(b[je]))) ++je;
      // Compare by value: skip leading zeros, then by length, then lexically.
      std::size_t is = i, js = j;
      while (is + 1 < ie && a[is] == '0') ++is;
      while (js + 1 < je && b[js] == '0') ++js;
      if (ie - is != je - js) return ie - is < je - js;
      const int c = a.compare(is, ie - is, b, js, je - js);
      if (c != 0) return c < 0;
      if (ie - i != je - j) return ie - i < je - j;  // fewer leading zeros first
      i = ie;
      j = je;
    } else {
      if (a[i] != b[j]) return a[i] < b[j];
      ++i;
      ++j;
    }
  }
  return a.size() - i < b.size() - j;
}

std::string FrameName(int index) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "frame_%04d.png", index);
  return buf;
}

std::string MaskName(int index) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "mask_%04d.png", index);
  return buf;
}

bool HasImageExtension(const fs::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".bmp" || ext == ".tif" ||
         ext == ".tiff" || ext == ".pgm" || ext == ".ppm" || ext == ".webp";
}

std::vector<FrameEntry> ListFrameFolder(const fs::path& folder) {
  std::error_code ec;
  if (!fs::exists(folder, ec)) throw InputError(folder.string(), "no such folder");
  if (!fs::is_directory(folder, ec)) {
    throw InputError(folder.string(), "is not a folder");
  }
  static const std::regex kNumbered(R"((frame|mask)_(\d+)\.[A-Za-z]+)");
  std::map<int, FrameEntry> numbered;
  std::vector<fs::path> others;
  for (const auto& entry : fs::directory_iterator(folder, ec)) {
    if (!entry.is_regular_file() || !HasImageExtension(entry.path())) continue;
    const std::string name = entry.path().filename().string();
    if (!name.empty() && name[0] == '.') continue;
    std::smatch m;
    if (std::regex_match(name, m, kNumbered)) {
      const std::string digits = m[2].str();
      if (digits.size() > 8) {
        throw InputError(entry.path().string(), "frame number is too large");
      }
      const int index = std::stoi(digits);
      FrameEntry& e = numbered[index];
      e.index = index;
      (m[1].str() == "frame" ? e.image : e.mask) = entry.path();
    } else {
      others.push_back(entry.path());
    }
  }
  if (ec) throw InputError(folder.string(), "cannot be listed: " + ec.message());
  std::vector<FrameEntry> frames;
  if (!numbered.empty()) {
    for (auto& [index, e] : numbered) frames.push_back(e);
  } else {
    std::sort(others.begin(), others.end(), [](const fs::path& a, const fs::path& b) {
      return NaturalLess(a.filename().string(), b.filename().string());
    });
    for (std::size_t i = 0; i < others.size(); ++i) {
      frames.push_back({static_cast<int>(i), others[i], {}});
    }
  }
  if (frames.empty()) throw InputError(folder.string(), "holds no image");
  return frames;
}

MaskSequence ReadMaskFolder(const fs::path& folder, bool with_images) {
  return ReadMaskFolder(folder, with_images ? ColourFrames::kNow : ColourFrames::kNone);
}

MaskSequence ReadMaskFolder(const fs::path& folder, ColourFrames colour_frames, int threads,
                            CroppedMasks* cropped) {
  // Every file decoded first, on every core (decoding is most of the time
  // of a long reference; ParallelFor names the first bad file in order),
  // then checked in order.
  const std::vector<FrameEntry> entries = ListFrameFolder(folder);
  const int n = static_cast<int>(entries.size());
  const bool with_images = colour_frames != ColourFrames::kNone;
  // Named, not decoded: every frame has a mask and an image of its own.
  const bool later = colour_frames == ColourFrames::kLater &&
                     std::all_of(entries.begin(), entries.end(), [](const FrameEntry& e) {
                       return !e.mask.empty() && !e.image.empty();
                     });
  std::vector<cv::Mat> images(n), masks(n);
  std::vector<cv::Size> sizes(n);
  if (cropped != nullptr) *cropped = CroppedMasks(n);
  ParallelFor(
      n,
      [&](int i) {
        const FrameEntry& e = entries[i];
        const bool from_image = e.mask.empty();
        // The image is decoded once, for its colours and, without a mask of
        // its own, for the mask it carries.
        if (((with_images && !later) || from_image) && !e.image.empty()) {
          images[i] = ReadImage(e.image);
        }
        // A photo or a colour frame where a mask belongs is refused (a
        // reference's frame may be all person: its coverage is not checked).
        if (from_image) CheckLooksLikeMask(images[i], e.image, /*coverage=*/false);
        masks[i] = from_image ? MaskFromImage(images[i]) : ReadPersonMask(e.mask, false);
        sizes[i] = masks[i].size();
        if (cropped != nullptr) {
          cropped->Set(i, masks[i]);
          masks[i].release();
        }
      },
      threads);
  MaskSequence seq;
  bool colours = with_images;
  cv::Size size;
  for (int i = 0; i < n; ++i) {
    const FrameEntry& e = entries[i];
    const bool from_image = e.mask.empty();
    cv::Mat image = std::move(images[i]), mask = std::move(masks[i]);
    const fs::path& source = from_image ? e.image : e.mask;
    if (i == 0) size = sizes[i];
    CheckSameSize(sizes[i], size, source, "the folder's first mask");
    if (colours && later) {
      seq.image_files.push_back(e.image);
    } else if (colours) {
      // No colours for the sequence when a frame has none: a mask without
      // its image, or an image without alpha taken as the mask itself.
      if (image.empty() || (from_image && image.channels() != 4)) {
        colours = false;
        seq.images.clear();
      } else {
        CheckSameSize(image, sizes[i], e.image, "its mask");
        seq.images.push_back(std::move(image));
      }
    }
    seq.indices.push_back(e.index);
    if (cropped == nullptr) seq.masks.push_back(std::move(mask));
  }
  return seq;
}

cv::Mat ReadImageOfSize(const fs::path& path, cv::Size size) {
  cv::Mat image = ReadImage(path);
  CheckSameSize(image, size, path, "its mask");
  return image;
}

}  // namespace cmotion
