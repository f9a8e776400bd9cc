#include "cmotion/render/fill.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <opencv2/imgproc.hpp>
#include <opencv2/photo.hpp>

#include "cmotion/core/check.h"

namespace cmotion {

void FillOptions::Check() const {
  CMOTION_CHECK_GE(radius, 1);
  CMOTION_CHECK_GE(coarse_rounds, 1);
  CMOTION_CHECK_GE(fine_rounds, 1);
  CMOTION_CHECK_GE(passes, 1);
  CMOTION_CHECK_GT(coarsest_depth, 0.0);
  CMOTION_CHECK_GE(most_refined, 1);
  CMOTION_CHECK_GE(starts, 1);
}

namespace {

// One pyramid level, padded by the patch radius (reflected) so that every
// pixel of the image is the centre of a whole patch.
struct Level {
  cv::Mat image;   // CV_32FC3, padded
  cv::Mat hole;    // CV_8UC1, padded, 1 in the hole
  cv::Mat source;  // CV_8UC1, padded, 1 where a wholly known patch is centred
  std::vector<cv::Point> sources;
  cv::Size size;  // unpadded
};

// The image and hole halved, the hole grown to every coarse pixel that any
// hole pixel falls in, the known pixels averaged alone.
void Halve(const cv::Mat& image, const cv::Mat& hole, cv::Mat* half_image, cv::Mat* half_hole) {
  const cv::Size half((image.cols + 1) / 2, (image.rows + 1) / 2);
  cv::Mat known;
  cv::Mat(hole == 0).convertTo(known, CV_32F, 1.0 / 255.0);
  cv::Mat weighted;
  std::vector<cv::Mat> channels(3, known);
  cv::Mat known3;
  cv::merge(channels, known3);
  cv::multiply(image, known3, weighted);
  cv::Mat sum, share;
  cv::resize(weighted, sum, half, 0, 0, cv::INTER_AREA);
  cv::resize(known, share, half, 0, 0, cv::INTER_AREA);
  *half_image = cv::Mat(half, CV_32FC3, cv::Scalar::all(0));
  for (int y = 0; y < half.height; ++y) {
    const cv::Vec3f* s = sum.ptr<cv::Vec3f>(y);
    const float* k = share.ptr<float>(y);
    cv::Vec3f* o = half_image->ptr<cv::Vec3f>(y);
    for (int x = 0; x < half.width; ++x)
      if (k[x] > 1e-6f) o[x] = s[x] / k[x];
  }
  *half_hole = share < 0.999f;
  *half_hole /= 255;
}

Level MakeLevel(const cv::Mat& image, const cv::Mat& hole, int r) {
  Level level;
  level.size = image.size();
  cv::copyMakeBorder(image, level.image, r, r, r, r, cv::BORDER_REFLECT_101);
  cv::copyMakeBorder(hole, level.hole, r, r, r, r, cv::BORDER_REFLECT_101);
  cv::Mat known = level.hole == 0;
  cv::Mat whole;
  cv::erode(known, whole, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(2 * r + 1, 2 * r + 1)),
            cv::Point(-1, -1), 1, cv::BORDER_CONSTANT, cv::Scalar(0));
  level.source = cv::Mat::zeros(level.image.size(), CV_8UC1);
  for (int y = r; y < r + level.size.height; ++y)
    for (int x = r; x < r + level.size.width; ++x)
      if (whole.at<uchar>(y, x)) {
        level.source.at<uchar>(y, x) = 1;
        level.sources.emplace_back(x, y);
      }
  return level;
}

class Completion {
 public:
  Completion(Level* level, int r, std::mt19937_64* random)
      : level_(*level), r_(r), random_(*random) {
    // Targets: the centres (inside the image) whose patch touches the hole.
    cv::Mat touching;
    cv::dilate(level_.hole, touching,
               cv::getStructuringElement(cv::MORPH_RECT, cv::Size(2 * r + 1, 2 * r + 1)));
    index_ = cv::Mat(level_.image.size(), CV_32SC1, cv::Scalar(-1));
    for (int y = r; y < r + level_.size.height; ++y)
      for (int x = r; x < r + level_.size.width; ++x)
        if (touching.at<uchar>(y, x)) {
          index_.at<int>(y, x) = static_cast<int>(targets_.size());
          targets_.emplace_back(x, y);
        }
    match_.resize(targets_.size());
    distance_.resize(targets_.size());
  }

  // Matches from the next coarser level (in its unpadded coordinates, -1
  // where none), doubled; a random source where that lands on no source.
  void Start(const cv::Mat& coarse_match) {
    for (size_t t = 0; t < targets_.size(); ++t) {
      cv::Point m(-1, -1);
      if (!coarse_match.empty()) {
        const cv::Point u = targets_[t] - cv::Point(r_, r_);
        const cv::Point c(std::min(u.x / 2, coarse_match.cols - 1),
                          std::min(u.y / 2, coarse_match.rows - 1));
        const cv::Vec2i s = coarse_match.at<cv::Vec2i>(c);
        if (s[0] >= 0)
          m = cv::Point(2 * s[0] + (u.x - 2 * c.x), 2 * s[1] + (u.y - 2 * c.y)) + cv::Point(r_, r_);
      }
      if (!IsSource(m)) m = RandomSource();
      match_[t] = m;
      distance_[t] = Distance(targets_[t], m, std::numeric_limits<float>::max());
    }
  }

  void Match(int passes) {
    for (int pass = 0; pass < passes; ++pass) {
      const bool forward = pass % 2 == 0;
      const int step = forward ? 1 : -1;
      const int count = static_cast<int>(targets_.size());
      for (int k = 0; k < count; ++k) {
        const int t = forward ? k : count - 1 - k;
        const cv::Point p = targets_[t];
        for (const cv::Point d : {cv::Point(step, 0), cv::Point(0, step)}) {
          const int n = index_.at<int>(p - d);
          if (n >= 0) Try(t, match_[n] + d);
        }
        for (int reach = std::max(level_.size.width, level_.size.height); reach >= 1; reach /= 2) {
          std::uniform_int_distribution<int> offset(-reach, reach);
          Try(t, match_[t] + cv::Point(offset(random_), offset(random_)));
        }
      }
    }
  }

  // Every hole pixel the weighted mean of the pixels the patches covering it
  // copy there; a patch's weight falls with its distance to its match
  // (Wexler et al.'s similarity, its scale the distances' 75th percentile).
  void Vote() {
    std::vector<float> sorted(distance_);
    const size_t q = sorted.size() * 3 / 4;
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(q), sorted.end());
    const float scale = std::max(sorted[q], 1e-3f);
    cv::Mat sum(level_.image.size(), CV_32FC3, cv::Scalar::all(0));
    cv::Mat weight(level_.image.size(), CV_32FC1, cv::Scalar(0));
    for (size_t t = 0; t < targets_.size(); ++t) {
      const float w = std::exp(-distance_[t] / (2.0f * scale));
      const cv::Point p = targets_[t], m = match_[t];
      for (int dy = -r_; dy <= r_; ++dy) {
        const uchar* h = level_.hole.ptr<uchar>(p.y + dy);
        const cv::Vec3f* s = level_.image.ptr<cv::Vec3f>(m.y + dy);
        cv::Vec3f* o = sum.ptr<cv::Vec3f>(p.y + dy);
        float* wo = weight.ptr<float>(p.y + dy);
        for (int dx = -r_; dx <= r_; ++dx) {
          if (!h[p.x + dx]) continue;
          o[p.x + dx] += w * s[m.x + dx];
          wo[p.x + dx] += w;
        }
      }
    }
    for (int y = 0; y < level_.image.rows; ++y) {
      const uchar* h = level_.hole.ptr<uchar>(y);
      const cv::Vec3f* s = sum.ptr<cv::Vec3f>(y);
      const float* w = weight.ptr<float>(y);
      cv::Vec3f* o = level_.image.ptr<cv::Vec3f>(y);
      for (int x = 0; x < level_.image.cols; ++x)
        // Per channel (cv::Vec's division multiplies by the reciprocal,
        // which overflows for the tiniest weights).
        if (h[x] && w[x] > 0) o[x] = cv::Vec3f(s[x][0] / w[x], s[x][1] / w[x], s[x][2] / w[x]);
    }
    for (size_t t = 0; t < targets_.size(); ++t)
      distance_[t] = Distance(targets_[t], match_[t], std::numeric_limits<float>::max());
  }

  double TotalDistance() const {
    double total = 0;
    for (float d : distance_) total += static_cast<double>(d);
    return total;
  }

  // The matches in unpadded coordinates, -1 where the pixel is no target.
  cv::Mat Matches() const {
    cv::Mat out(level_.size, CV_32SC2, cv::Scalar(-1, -1));
    for (size_t t = 0; t < targets_.size(); ++t)
      out.at<cv::Vec2i>(targets_[t] - cv::Point(r_, r_)) =
          cv::Vec2i(match_[t].x - r_, match_[t].y - r_);
    return out;
  }

 private:
  bool IsSource(cv::Point p) const {
    return p.x >= 0 && p.y >= 0 && p.x < level_.source.cols && p.y < level_.source.rows &&
           level_.source.at<uchar>(p) != 0;
  }

  cv::Point RandomSource() {
    std::uniform_int_distribution<size_t> pick(0, level_.sources.size() - 1);
    return level_.sources[pick(random_)];
  }

  void Try(int t, cv::Point candidate) {
    if (!IsSource(candidate) || candidate == match_[t]) return;
    const float d = Distance(targets_[t], candidate, distance_[t]);
    if (d < distance_[t]) {
      distance_[t] = d;
      match_[t] = candidate;
    }
  }

  // Sum of squared differences over the two patches, given up once past
  // `bound`.
  float Distance(cv::Point a, cv::Point b, float bound) const {
    float total = 0;
    for (int dy = -r_; dy <= r_; ++dy) {
      const float* pa = level_.image.ptr<float>(a.y + dy) + 3 * (a.x - r_);
      const float* pb = level_.image.ptr<float>(b.y + dy) + 3 * (b.x - r_);
      for (int i = 0; i < 3 * (2 * r_ + 1); ++i) {
        const float d = pa[i] - pb[i];
        total += d * d;
      }
      if (total >= bound) return total;
    }
    return total;
  }

  Level& level_;
  const int r_;
  std::mt19937_64& random_;
  std::vector<cv::Point> targets_, match_;
  std::vector<float> distance_;
  cv::Mat index_;
};

// The pyramid: image (CV_32FC3) and hole (0/1) halved until the hole is
// shallow (its deepest point within coarsest_depth) or the image small.
void BuildPyramid(const cv::Mat& image, const cv::Mat& binary, const FillOptions& options,
                  std::vector<cv::Mat>* images, std::vector<cv::Mat>* holes) {
  const int r = options.radius;
  cv::Mat depth;
  cv::distanceTransform(binary, depth, cv::DIST_L2, 3);
  double deepest = 0;
  cv::minMaxLoc(depth, nullptr, &deepest);
  images->assign(1, cv::Mat());
  holes->assign(1, binary / 255);
  image.convertTo((*images)[0], CV_32FC3);
  while (deepest > options.coarsest_depth &&
         std::min(images->back().cols, images->back().rows) / 2 >= 4 * (2 * r + 1)) {
    cv::Mat half_image, half_hole;
    Halve(images->back(), holes->back(), &half_image, &half_hole);
    images->push_back(half_image);
    holes->push_back(half_hole);
    deepest /= 2;
  }
}

// A level's start: its image with the hole smoothly inpainted (the
// coarsest) or taken from the coarser level's completion, enlarged.
cv::Mat StartLevel(const cv::Mat& image, const cv::Mat& h, const cv::Mat& filled) {
  cv::Mat start = image.clone();
  if (filled.empty()) {
    cv::Mat bytes, smooth;
    start.convertTo(bytes, CV_8UC3);
    cv::inpaint(bytes, h * 255, smooth, 3, cv::INPAINT_TELEA);
    smooth.convertTo(start, CV_32FC3);
  } else {
    cv::Mat up;
    cv::resize(filled, up, start.size(), 0, 0, cv::INTER_LINEAR);
    up.copyTo(start, h);
  }
  return start;
}

// One level completed from `start`, in `starts` attempts (from several
// random starts at the coarsest level: the completion whose patches match
// best is kept, for where a pattern's phase is taken matters there, and it
// is cheap), `rounds` rounds of matching and voting each. The matches and
// the filled image go on to the next level. False when the level has no
// source patches.
bool CompleteLevel(const cv::Mat& start, const cv::Mat& h, int rounds, int starts,
                   const FillOptions& options, std::mt19937_64* random, cv::Mat* matches,
                   cv::Mat* filled) {
  const int r = options.radius;
  double best = std::numeric_limits<double>::max();
  for (int attempt = 0; attempt < starts; ++attempt) {
    Level level = MakeLevel(start, h, r);
    if (level.sources.empty()) return false;
    Completion completion(&level, r, random);
    completion.Start(*matches);
    for (int round = 0; round < rounds; ++round) {
      completion.Match(options.passes);
      completion.Vote();
    }
    const double total = completion.TotalDistance();
    if (total < best) {
      best = total;
      *matches = completion.Matches();
      *filled = level.image(cv::Rect(r, r, level.size.width, level.size.height)).clone();
    }
  }
  return true;
}

}  // namespace

cv::Mat FillHole(const cv::Mat& image, const cv::Mat& hole, const FillOptions& options) {
  options.Check();
  CMOTION_CHECK_EQ(image.type(), CV_8UC3);
  CMOTION_CHECK_EQ(hole.type(), CV_8UC1);
  CMOTION_CHECK(image.size() == hole.size());
  cv::Mat binary = hole != 0;
  if (cv::countNonZero(binary) == 0) return image.clone();
  std::vector<cv::Mat> images, holes;
  BuildPyramid(image, binary, options, &images, &holes);

  std::mt19937_64 random(options.seed);
  cv::Mat filled, matches;
  const int levels = static_cast<int>(images.size());
  // The finest level refined: the first whose hole is small enough (the
  // coarsest always).
  int finest = 0;
  while (finest < levels - 1 &&
         cv::countNonZero(holes[static_cast<size_t>(finest)]) > options.most_refined)
    ++finest;
  for (int l = levels - 1; l >= finest; --l) {
    const cv::Mat& h = holes[static_cast<size_t>(l)];
    const cv::Mat start = StartLevel(images[static_cast<size_t>(l)], h, filled);
    const int rounds = levels == 1
                           ? options.fine_rounds
                           : options.fine_rounds +
                                 (options.coarse_rounds - options.fine_rounds) * l / (levels - 1);
    const int starts = filled.empty() ? options.starts : 1;
    if (!CompleteLevel(start, h, rounds, starts, options, &random, &matches, &filled)) {
      cv::Mat out;
      cv::inpaint(image, binary, out, 5, cv::INPAINT_TELEA);
      return out;
    }
  }
  if (finest > 0) cv::resize(filled, filled, image.size(), 0, 0, cv::INTER_LINEAR);
  cv::Mat out;
  filled.convertTo(out, CV_8UC3);
  image.copyTo(out, binary == 0);
  return out;
}

}  // namespace cmotion
