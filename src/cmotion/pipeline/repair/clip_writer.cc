#include "cmotion/pipeline/repair/clip_writer.h"

#include "cmotion/core/check.h"
#include "cmotion/pipeline/repair/damaged_frame.h"
#include "cmotion/pipeline/repair/find_missing.h"
#include "cmotion/pipeline/repair/person_masks.h"

namespace cmotion::repair {
namespace {

// The repaired frames written as their turn comes.
class RepairedFrames {
 public:
  RepairedFrames(std::vector<GapResult>* gaps, const cv::Mat& background,
                 const std::vector<cv::Mat>& besides, const FrameSink& sink,
                 const ProgressSink& progress, int total)
      : gaps_(*gaps),
        background_(background),
        besides_(besides),
        sink_(sink),
        progress_(progress),
        total_(total) {}

  // Frames next..end-1, all in gaps; `damaged` (may be null): frame end-1
  // as it is, kept outside the person (keep_damaged_background).
  void UpTo(int end, const cv::Mat* damaged = nullptr) {
    for (; next_ < end; ++next_) {
      while (g_ < gaps_.size() && gaps_[g_].gap.last < next_) {
        gaps_[g_].frames.clear();
        gaps_[g_].masks.clear();
        ++g_;
      }
      CMOTION_CHECK(g_ < gaps_.size() && gaps_[g_].gap.first <= next_);
      const int k = next_ - gaps_[g_].gap.first;
      const cv::Mat& mask = gaps_[g_].masks[k];
      if (damaged != nullptr && next_ == end - 1 && cv::countNonZero(mask) > 0) {
        sink_(next_,
              KeepAroundPerson(*damaged, gaps_[g_].frames[k], mask, background_, besides_[g_]),
              mask, true);
      } else {
        sink_(next_, gaps_[g_].frames[k], mask, true);
      }
      if (progress_) progress_(next_ + 1, total_);
    }
  }
  // A good frame was written: the next is one past it.
  void Passed(int i) { next_ = i + 1; }

 private:
  std::vector<GapResult>& gaps_;
  const cv::Mat& background_;
  const std::vector<cv::Mat>& besides_;
  const FrameSink& sink_;
  const ProgressSink& progress_;
  const int total_;
  std::size_t g_ = 0;
  int next_ = 0;
};

}  // namespace

void WriteClip(const ClipSource& clip, const PersonMasks& masks, const std::vector<bool>& missing,
               const ClipRepairOptions& options, const cv::Mat& background,
               const std::vector<cv::Mat>& besides, std::vector<GapResult>* gaps,
               const FrameSink& sink, const ProgressSink& progress) {
  const int n = clip.frames();
  RepairedFrames repaired(gaps, background, besides, sink, progress, n);
  clip.ForEach([&](int i, const cv::Mat& image) {
    repaired.UpTo(i);
    if (missing[i]) {
      const bool keep = options.keep_damaged_background && !IsBlank(image, options);
      repaired.UpTo(i + 1, keep ? &image : nullptr);
    } else {
      sink(i, image, masks.Of(i, image), false);
      if (progress) progress(i + 1, n);
      repaired.Passed(i);
    }
    return true;
  });
  repaired.UpTo(n);
  for (GapResult& r : *gaps) r.frames.clear(), r.masks.clear();
}

}  // namespace cmotion::repair
