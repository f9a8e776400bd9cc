#include "cmotion/pipeline/repair/gap_frames.h"

#include <algorithm>
#include <map>

#include <opencv2/imgproc.hpp>

#include "cmotion/pipeline/repair/person_masks.h"

namespace cmotion::repair {

GapFrames::GapFrames(const ClipSource& clip, const PersonMasks& masks,
                     const std::vector<FrameSpan>& gaps, const std::vector<bool>& missing,
                     int sides, int self_window)
    : clip_(clip),
      masks_(masks),
      gaps_(gaps),
      missing_(missing),
      sides_(sides),
      self_window_(self_window),
      contexts_(gaps.size()),
      own_before_(gaps.size()),
      own_after_(gaps.size()) {
  for (std::size_t g = 0; g < gaps.size(); ++g) contexts_[g].gap = gaps[g];
}

GapFrames::Crop GapFrames::CropOf(const ClipFrame& f) {
  cv::Rect box = cv::boundingRect(f.mask);
  const int pad = std::max(4, box.height / 10);
  box = cv::Rect(box.x - pad, box.y - pad, box.width + 2 * pad, box.height + 2 * pad) &
        cv::Rect(0, 0, f.mask.cols, f.mask.rows);
  if (box.area() == 0) box = cv::Rect(0, 0, 1, 1);
  return Crop{f.index, box, f.image(box).clone(), f.mask(box).clone()};
}

std::vector<ClipFrame> GapFrames::Assemble(std::vector<Crop>* crops) {
  std::vector<ClipFrame> frames;
  if (crops->empty()) return frames;
  cv::Rect all = crops->front().box;
  for (const Crop& c : *crops) all |= c.box;
  for (Crop& c : *crops) {
    ClipFrame f{c.index, cv::Mat(all.size(), CV_8UC3, cv::Scalar::all(0)),
                cv::Mat(all.size(), CV_8UC1, cv::Scalar(0))};
    const cv::Rect at = c.box - all.tl();
    c.image.copyTo(f.image(at));
    c.mask.copyTo(f.mask(at));
    c = {};
    frames.push_back(std::move(f));
  }
  crops->clear();
  return frames;
}

void GapFrames::Gather(const std::vector<bool>& which, bool context, bool runs) {
  const int n = clip_.frames();
  const int reach = runs ? std::max(sides_, self_window_) : sides_;
  std::map<int, std::vector<Wanted>> wanted;
  for (std::size_t g = 0; g < gaps_.size(); ++g) {
    if (!which[g]) continue;
    for (const int dir : {-1, +1}) {
      bool unbroken = true;
      int found = 0;
      for (int i = dir < 0 ? gaps_[g].first - 1 : gaps_[g].last + 1;
           i >= 0 && i < n && found < reach; i += dir) {
        if (missing_[i]) {
          unbroken = false;
          continue;
        }
        const bool c = context && found < sides_, r = runs && unbroken;
        if (c || r) wanted[i].push_back({g, dir < 0, c, r});
        ++found;
      }
    }
  }
  if (wanted.empty()) return;
  clip_.ForEach([&](int i, const cv::Mat& image) {
    const auto it = wanted.find(i);
    if (it != wanted.end()) {
      const ClipFrame frame{i, image.clone(), masks_.Of(i, image)};
      for (const Wanted& w : it->second) {
        if (w.context)
          (w.before ? contexts_[w.gap].before : contexts_[w.gap].after).push_back(frame);
        if (w.run) (w.before ? own_before_[w.gap] : own_after_[w.gap]).push_back(CropOf(frame));
      }
    }
    return i < wanted.rbegin()->first;
  });
}

std::vector<GapContext> GapFrames::TakeContexts(const cv::Mat& background) {
  // Before: nearest first (gathered in clip order).
  for (GapContext& c : contexts_) {
    c.background = background;
    std::reverse(c.before.begin(), c.before.end());
  }
  return std::move(contexts_);
}

OwnMotion GapFrames::TakeOwnMotion(std::size_t g) {
  return OwnMotion{Assemble(&own_before_[g]), Assemble(&own_after_[g])};
}

}  // namespace cmotion::repair
