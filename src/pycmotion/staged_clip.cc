#include "staged_clip.h"

#include <unistd.h>

#include <atomic>

#include "arrays.h"
#include "cmotion/core/error.h"
#include "cmotion/io/frame_folder.h"
#include "cmotion/io/image_io.h"
#include "inputs.h"

namespace cmotion::py_module {
namespace {

namespace fs = std::filesystem;

fs::path MakeTemporary() {
  static std::atomic<int> count{0};
  const fs::path dir = fs::temp_directory_path() /
                       ("cmotion-py-" + std::to_string(getpid()) + "-" + std::to_string(count++));
  fs::create_directories(dir);
  return dir;
}

// Writes every image of `images` (None entries left out) into `folder`.
void WriteImages(const py::handle& images, const fs::path& folder, bool masks) {
  fs::create_directories(folder);
  const std::string what = masks ? "masks" : "frames";
  int k = 0;
  const auto write = [&](const py::handle& item) {
    if (!item.is_none()) {
      const std::string where = what + "[" + std::to_string(k) + "]";
      const cv::Mat image = masks ? MaskFromArray(item, where) : ImageFromArray(item, where);
      WritePng(folder / (masks ? MaskName(k) : FrameName(k)), image);
    }
    ++k;
  };
  if (py::isinstance<py::array>(images)) {
    const py::array a = py::reinterpret_borrow<py::array>(images);
    if (a.ndim() < 3) throw InputError(what, "expected N images");
    for (py::ssize_t i = 0; i < a.shape(0); ++i) write(a[py::int_(i)]);
  } else if (py::isinstance<py::sequence>(images) && !py::isinstance<py::str>(images)) {
    for (const py::handle item : images) write(item);
  } else {
    throw InputError(what, "expected a path, an array or a list of arrays");
  }
  if (k == 0) throw InputError(what, "is empty");
}

}  // namespace

StagedClip::StagedClip(const py::handle& frames, const py::handle& masks) {
  const bool frames_path = IsPath(frames), masks_path = !masks.is_none() && IsPath(masks);
  if (!frames_path || (!masks.is_none() && !masks_path)) temporary_ = MakeTemporary();
  try {
    if (frames_path) {
      clip_ = clip_name_ = PathText(frames);
    } else {
      WriteImages(frames, temporary_ / "clip", false);
      clip_ = (temporary_ / "clip").string();
      clip_name_ = "(arrays)";
    }
    if (masks_path) {
      masks_ = masks_name_ = PathText(masks);
    } else if (!masks.is_none()) {
      WriteImages(masks, temporary_ / "masks", true);
      masks_ = (temporary_ / "masks").string();
      masks_name_ = "(arrays)";
    }
  } catch (...) {
    std::error_code ec;
    if (!temporary_.empty()) fs::remove_all(temporary_, ec);
    throw;
  }
}

StagedClip::~StagedClip() {
  std::error_code ec;
  if (!temporary_.empty()) fs::remove_all(temporary_, ec);
}

}  // namespace cmotion::py_module
