#include "cmotion/pipeline/repair/clip_source.h"

#include <algorithm>
#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <set>
#include <thread>

#include "cmotion/core/check.h"
#include "cmotion/core/error.h"
#include "cmotion/io/frame_folder.h"
#include "cmotion/io/image_io.h"
#include "cmotion/io/video_io.h"
#include "cmotion/segment/silhouettes.h"

namespace cmotion {
namespace fs = std::filesystem;

ClipSource::ClipSource(fs::path path, bool read_ahead)
    : path_(std::move(path)), read_ahead_(read_ahead) {
  std::error_code ec;
  if (fs::is_directory(path_, ec)) {
    folder_ = true;
    const std::vector<FrameEntry> entries = ListFrameFolder(path_);
    int last = -1;
    for (const FrameEntry& e : entries) {
      if (!e.image.empty() || !e.mask.empty()) last = std::max(last, e.index);
    }
    frames_ = last + 1;
    present_.assign(frames_, false);
    images_.resize(frames_);
    masks_.resize(frames_);
    for (const FrameEntry& e : entries) {
      if (e.index < 0 || e.index >= frames_) continue;
      // An image with a mask of its own is the frame; one without is a
      // frame when the folder names it frame_NNNN (a mask alone is not).
      if (!e.image.empty() && e.image != e.mask) {
        images_[e.index] = e.image;
        present_[e.index] = true;
      }
      if (!e.mask.empty()) {
        masks_[e.index] = e.mask;
        own_masks_ = true;
      }
    }
    int first = -1;
    for (int i = 0; i < frames_ && first < 0; ++i) {
      if (present_[i]) first = i;
    }
    if (first < 0) throw InputError(path_.string(), "holds no frame images");
    size_ = Read(first).size();
    return;
  }
  if (!fs::exists(path_, ec)) throw InputError(path_.string(), "does not exist");
  if (!IsVideoPath(path_)) {
    throw InputError(path_.string(), "is neither a frame folder nor a video file cmotion reads");
  }
  VideoReader reader(path_);
  fps_ = reader.fps() > 0 ? reader.fps() : 25;
  cv::Mat frame;
  while (reader.Read(&frame)) {
    if (frames_ == 0) size_ = frame.size();
    ++frames_;
  }
  if (frames_ == 0) throw InputError(path_.string(), "has no decodable frame");
  present_.assign(frames_, true);
}

fs::path ClipSource::own_mask(int index) const { return folder_ ? masks_[index] : fs::path(); }

void ClipSource::ForEach(const std::function<bool(int, const cv::Mat&)>& f) const {
  if (!read_ahead_) {
    ForEachHere(f);
    return;
  }
  // A thread decodes up to kAhead frames ahead of `f`; its error, or the
  // end, comes in turn.
  constexpr std::size_t kAhead = 3;
  struct Item {
    int index = -1;
    cv::Mat image;
    bool end = false;
    std::exception_ptr error;
  };
  std::mutex mutex;
  std::condition_variable changed;
  std::deque<Item> ready;
  bool stop = false;
  const auto push = [&](Item item) {
    std::unique_lock<std::mutex> lock(mutex);
    changed.wait(lock, [&] { return stop || ready.size() < kAhead; });
    if (stop) return false;
    ready.push_back(std::move(item));
    changed.notify_all();
    return true;
  };
  std::thread reader([&] {
    try {
      // A folder's frame is read fresh; a video's is the decoder's buffer.
      ForEachHere([&](int i, const cv::Mat& image) {
        return push({i, folder_ ? image : image.clone(), false, {}});
      });
      push({-1, {}, true, {}});
    } catch (...) {
      push({-1, {}, true, std::current_exception()});
    }
  });
  std::exception_ptr error;
  try {
    for (;;) {
      Item item;
      {
        std::unique_lock<std::mutex> lock(mutex);
        changed.wait(lock, [&] { return !ready.empty(); });
        item = std::move(ready.front());
        ready.pop_front();
        changed.notify_all();
      }
      if (item.end) {
        error = item.error;
        break;
      }
      if (!f(item.index, item.image)) break;
    }
  } catch (...) {
    error = std::current_exception();
  }
  {
    std::lock_guard<std::mutex> lock(mutex);
    stop = true;
  }
  changed.notify_all();
  reader.join();
  if (error) std::rethrow_exception(error);
}

void ClipSource::ForEachHere(const std::function<bool(int, const cv::Mat&)>& f) const {
  if (folder_) {
    for (int i = 0; i < frames_; ++i) {
      if (present_[i] && !f(i, Read(i))) return;
    }
    return;
  }
  VideoReader reader(path_);
  cv::Mat frame;
  for (int i = 0; i < frames_ && reader.Read(&frame); ++i) {
    if (!f(i, frame)) return;
  }
}

cv::Mat ClipSource::Read(int index) const {
  CMOTION_CHECK(index >= 0 && index < frames_ && present_[index]);
  if (folder_) {
    cv::Mat image = AsBgr(ReadImage(images_[index]));
    if (!size_.empty()) CheckSameSize(image, size_, images_[index], "the clip's first frame");
    return image;
  }
  cv::Mat out;
  ForEachHere([&](int i, const cv::Mat& frame) {
    if (i < index) return true;
    out = frame.clone();
    return false;
  });
  return out;
}

cv::Mat ClipMedian(const ClipSource& clip, int samples) {
  std::vector<int> present;
  for (int i = 0; i < clip.frames(); ++i) {
    if (clip.present(i)) present.push_back(i);
  }
  CMOTION_CHECK(!present.empty() && samples >= 1);
  std::set<int> picks;
  const int count = std::min<int>(samples, present.size());
  for (int k = 0; k < count; ++k) picks.insert(present[k * present.size() / count]);
  std::vector<cv::Mat> sampled;
  clip.ForEach([&](int i, const cv::Mat& image) {
    if (picks.count(i)) sampled.push_back(image.clone());
    return i < *picks.rbegin();
  });
  return MedianImage(sampled);
}

}  // namespace cmotion
