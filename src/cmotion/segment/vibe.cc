#include "cmotion/segment/vibe.h"

#include <algorithm>
#include <cmath>

#include "cmotion/core/check.h"

namespace cmotion {
namespace {

constexpr int kDx[8] = {-1, 0, 1, -1, 1, -1, 0, 1};
constexpr int kDy[8] = {-1, -1, -1, 0, 0, 1, 1, 1};
constexpr int kBlock = 16;  // pixels compared together

// One row's classification: a block of pixels compared with one sample
// after another until every pixel of it has #min matches or the N samples
// are spent, which is the published count (at least #min of N within R)
// with the early exit taken per block. `model` points at the row's first
// pixel in sample 0's first channel plane. Compiled for AVX2 too, chosen
// at run time where the processor has it.
__attribute__((target_clones("avx2", "default"))) void ClassifyRow(
    const std::uint8_t* fb, const std::uint8_t* fg, const std::uint8_t* fr,
    const std::uint8_t* model, std::size_t pixels, int w, int n, int need, int radius,
    std::uint8_t* out) {
  // Narrow lanes, exactly: each channel's |difference| clipped at R (a
  // difference of R or more fails the test either way), so that the sum of
  // squares, at most 3 R² (R <= 147), fits 16 bits.
  const std::uint8_t r = static_cast<std::uint8_t>(radius);
  const std::uint16_t r2 = static_cast<std::uint16_t>(radius * radius);
  const std::uint8_t want = static_cast<std::uint8_t>(need);
  std::uint8_t count[kBlock];
  for (int x0 = 0; x0 < w; x0 += kBlock) {
    const int len = std::min(kBlock, w - x0);
    std::fill(count, count + len, 0);
    for (int k = 0; k < n; ++k) {
      const std::uint8_t* sb = model + static_cast<std::size_t>(k) * 3 * pixels + x0;
      const std::uint8_t* sg = sb + pixels;
      const std::uint8_t* sr = sg + pixels;
      const std::uint8_t* pb = fb + x0;
      const std::uint8_t* pg = fg + x0;
      const std::uint8_t* pr = fr + x0;
      std::uint8_t fewest = want;
      for (int x = 0; x < len; ++x) {
        const std::uint8_t db = std::min<std::uint8_t>(
            static_cast<std::uint8_t>(std::max(pb[x], sb[x]) - std::min(pb[x], sb[x])), r);
        const std::uint8_t dg = std::min<std::uint8_t>(
            static_cast<std::uint8_t>(std::max(pg[x], sg[x]) - std::min(pg[x], sg[x])), r);
        const std::uint8_t dr = std::min<std::uint8_t>(
            static_cast<std::uint8_t>(std::max(pr[x], sr[x]) - std::min(pr[x], sr[x])), r);
        const std::uint16_t d2 = static_cast<std::uint16_t>(db * db + dg * dg + dr * dr);
        count[x] = static_cast<std::uint8_t>(count[x] + (d2 < r2));
        fewest = std::min(fewest, count[x]);
      }
      if (fewest >= want) break;
    }
    for (int x = 0; x < len; ++x) out[x0 + x] = count[x] < want ? 255 : 0;
  }
}

}  // namespace

void VibeOptions::Check() const {
  CMOTION_CHECK(samples >= 1 && samples <= 255 && radius >= 0 && radius <= 147 &&
                min_matches >= 1 && min_matches <= samples)
      << "VibeOptions";
  CMOTION_CHECK(subsampling >= 1) << "VibeOptions.subsampling";
}

Vibe::Vibe(const VibeOptions& options) : o_(options), state_(options.seed ? options.seed : 1) {
  o_.Check();
  // Gaps between updates: geometric with success probability 1/φ (the
  // trials up to and including the next success), by inversion of evenly
  // spread quantiles, drawn at random from the table.
  const double log_keep = o_.subsampling > 1 ? std::log(1.0 - 1.0 / o_.subsampling) : -1e300;
  gaps_.resize(kGaps);
  for (int i = 0; i < kGaps; ++i) {
    const double u = (i + 0.5) / kGaps;
    gaps_[i] = 1 + static_cast<int>(std::floor(std::log(u) / log_keep));
  }
  self_gap_ = Gap();
  neighbour_gap_ = Gap();
}

int Vibe::Gap() { return gaps_[Next() & (kGaps - 1)]; }

void Vibe::Initialize(const cv::Mat& frame) {
  size_ = frame.size();
  const int w = size_.width, h = size_.height, n = o_.samples;
  pixels_ = static_cast<std::size_t>(w) * h;
  model_.assign(pixels_ * 3 * n, 0);
  for (int k = 0; k < n; ++k) {
    std::uint8_t* planes = &model_[static_cast<std::size_t>(k) * 3 * pixels_];
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        const int j = static_cast<int>(Next() & 7);
        const int nx = std::clamp(x + kDx[j], 0, w - 1), ny = std::clamp(y + kDy[j], 0, h - 1);
        const std::uint8_t* p = frame.ptr<std::uint8_t>(ny) + 3 * nx;
        const std::size_t i = static_cast<std::size_t>(y) * w + x;
        for (int c = 0; c < 3; ++c) planes[c * pixels_ + i] = p[c];
      }
    }
  }
}

cv::Mat Vibe::Apply(const cv::Mat& frame) {
  CMOTION_CHECK(frame.type() == CV_8UC3 && !frame.empty());
  if (model_.empty() || frame.size() != size_) {
    Initialize(frame);
    return cv::Mat::zeros(frame.size(), CV_8UC1);
  }
  cv::Mat out(frame.size(), CV_8UC1);
  const int w = size_.width, h = size_.height, n = o_.samples, need = o_.min_matches;
  // The frame and every sample held as channel planes, so that the
  // comparisons run with unit stride and vectorize.
  cv::split(frame, channels_);
  for (int y = 0; y < h; ++y) {
    const std::size_t row = static_cast<std::size_t>(y) * w;
    const std::uint8_t* fb = channels_[0].ptr<std::uint8_t>(y);
    const std::uint8_t* fgc = channels_[1].ptr<std::uint8_t>(y);
    const std::uint8_t* fr = channels_[2].ptr<std::uint8_t>(y);
    std::uint8_t* fg = out.ptr<std::uint8_t>(y);
    ClassifyRow(fb, fgc, fr, &model_[row], pixels_, w, n, need, o_.radius, fg);
    // The conservative, random, spatially propagated update of the row's
    // background pixels: each is drawn with probability 1/φ for its own
    // model and, independently, for a neighbour's; the gaps between draws
    // are geometric, so the coin need not be tossed for every pixel.
    for (int x = 0; x < w; ++x) {
      if (fg[x]) continue;
      const std::uint8_t value[3] = {fb[x], fgc[x], fr[x]};
      if (--self_gap_ <= 0) {
        self_gap_ = Gap();
        const int k = static_cast<int>((static_cast<std::uint64_t>(Next()) * n) >> 32);
        std::uint8_t* q = &model_[static_cast<std::size_t>(k) * 3 * pixels_ + row + x];
        for (int c = 0; c < 3; ++c) q[c * pixels_] = value[c];
      }
      if (--neighbour_gap_ <= 0) {
        neighbour_gap_ = Gap();
        const std::uint32_t pick = Next();
        const int j = static_cast<int>(pick & 7);
        const int nx = std::clamp(x + kDx[j], 0, w - 1), ny = std::clamp(y + kDy[j], 0, h - 1);
        const int k = static_cast<int>((static_cast<std::uint64_t>(pick >> 3) * n) >> 29);
        std::uint8_t* q = &model_[static_cast<std::size_t>(k) * 3 * pixels_ +
                                  static_cast<std::size_t>(ny) * w + nx];
        for (int c = 0; c < 3; ++c) q[c * pixels_] = value[c];
      }
    }
  }
  return out;
}

cv::Vec3b Vibe::Sample(int k, cv::Point p) const {
  CMOTION_CHECK(!model_.empty() && k >= 0 && k < o_.samples &&
                p.inside(cv::Rect(cv::Point(), size_)));
  const std::size_t i = static_cast<std::size_t>(p.y) * size_.width + p.x;
  cv::Vec3b v;
  for (int c = 0; c < 3; ++c) v[c] = model_[(static_cast<std::size_t>(k) * 3 + c) * pixels_ + i];
  return v;
}

cv::Mat Vibe::BackgroundAt(const cv::Mat& mask) const {
  CMOTION_CHECK(!model_.empty() && mask.size() == size_ && mask.type() == CV_8UC1);
  cv::Mat bg = cv::Mat::zeros(size_, CV_8UC3);
  const int w = size_.width, n = o_.samples;
  for (int y = 0; y < size_.height; ++y) {
    const std::uint8_t* mk = mask.ptr<std::uint8_t>(y);
    std::uint8_t* out = bg.ptr<std::uint8_t>(y);
    for (int x = 0; x < w; ++x) {
      if (!mk[x]) continue;
      const std::size_t i = static_cast<std::size_t>(y) * w + x;
      int s[3] = {0, 0, 0};
      for (int k = 0; k < n; ++k) {
        for (int c = 0; c < 3; ++c)
          s[c] += model_[(static_cast<std::size_t>(k) * 3 + c) * pixels_ + i];
      }
      for (int c = 0; c < 3; ++c) out[3 * x + c] = static_cast<std::uint8_t>((s[c] + n / 2) / n);
    }
  }
  return bg;
}

}  // namespace cmotion
