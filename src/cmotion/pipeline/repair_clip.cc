#include "cmotion/pipeline/repair_clip.h"

#include <algorithm>
#include <cmath>
#include <condition_variable>
#include <deque>
#include <exception>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <thread>

#include <opencv2/imgproc.hpp>

#include "cmotion/contour/contour.h"
#include "cmotion/core/check.h"
#include "cmotion/core/error.h"
#include "cmotion/core/median.h"
#include "cmotion/core/parallel.h"
#include "cmotion/io/frame_folder.h"
#include "cmotion/io/image_io.h"
#include "cmotion/io/video_io.h"
#include "cmotion/match/correspondence.h"
#include "cmotion/match/shape_distance.h"
#include "cmotion/pipeline/video_person.h"
#include "cmotion/segment/silhouettes.h"

namespace cmotion {
namespace fs = std::filesystem;
namespace {

bool PersonNamed(const ClipRepairOptions& o) {
  return o.person_id >= 0 || (o.person_seed.x >= 0 && o.person_seed.y >= 0);
}

// Where the person's masks come from, and each frame's.
class Masks {
 public:
  /// `person_frame`, `longest_gap`: for a person named in `o`
  /// (PersonNamed), the frame the seed is in and the longest gap named (the
  /// tracker bridges it); `report` gets the track chosen.
  Masks(const ClipSource& clip, const fs::path& folder, const cv::Mat& background,
        const ClipRepairOptions& o, int person_frame, int longest_gap, ClipRepairReport* report)
      : clip_(clip), background_(background) {
    if (PersonNamed(o) && (!folder.empty() || clip.has_own_masks())) {
      throw InputError(
          o.person_id >= 0 ? "--person-id" : "--person",
          "picks a person from masks extracted from the clip; " +
              std::string(folder.empty() ? "the clip has its own masks" : "--masks gives them"));
    }
    if (!folder.empty()) {
      for (const FrameEntry& e : ListFrameFolder(folder)) {
        if (e.index >= 0 && e.index < clip.frames()) {
          paths_[e.index] = !e.mask.empty() ? e.mask : e.image;
        }
      }
      from_ = "folder";
    } else if (clip.has_own_masks()) {
      for (int i = 0; i < clip.frames(); ++i) {
        if (!clip.own_mask(i).empty()) paths_[i] = clip.own_mask(i);
      }
      from_ = "clip";
    } else if (PersonNamed(o)) {
      from_ = "tracked";
      Track(o, person_frame, longest_gap, report);
    } else {
      from_ = "extracted";
    }
  }
  const std::string& from() const { return from_; }
  bool extracted() const { return from_ == "extracted" || from_ == "tracked"; }
  bool has(int index) const { return extracted() || paths_.count(index) > 0; }
  /// Whether frame `index` may hold the person: a tracked one only within
  /// the track's span.
  bool covers(int index) const {
    return from_ != "tracked" || (index >= track_.first && index <= track_.last());
  }
  /// The mask of frame `index` (its colours `image`); throws InputError when
  /// a mask file is absent or of another size.
  cv::Mat Of(int index, const cv::Mat& image) const {
    if (from_ == "tracked") {
      return covers(index) ? track_.FullMask(index, clip_.size())
                           : cv::Mat(cv::Mat::zeros(clip_.size(), CV_8UC1));
    }
    if (extracted()) return LargestComponent(ForegroundAgainst(image, background_));
    const auto it = paths_.find(index);
    if (it == paths_.end()) {
      throw InputError(from_ == "folder" ? "--masks" : "--video",
                       "has no mask for frame " + std::to_string(index));
    }
    cv::Mat mask = ReadMask(it->second);
    CheckSameSize(mask, image.size(), it->second, "the clip's frames");
    return mask;
  }

 private:
  // Everyone tracked against the clip's median, the person named kept.
  void Track(const ClipRepairOptions& o, int frame, int longest_gap, ClipRepairReport* report) {
    const bool by_id = o.person_id >= 0;
    const std::string flag = by_id ? "--person-id" : "--person";
    if (!by_id && (frame < 0 || frame >= clip_.frames() || !clip_.present(frame))) {
      throw InputError("--person-frame", "frame " + std::to_string(frame) + " is not in the clip");
    }
    VideoTrackOptions vo;
    vo.silhouettes.method = BackgroundMethod::kMedian;
    // A named gap is bridged, so that the person is one track either side
    // of it; by id, the tracks are `silhouettes --all`'s, whose ids they name.
    if (!by_id) vo.tracks.max_missed = std::max(vo.tracks.max_missed, longest_gap + 2);
    VideoTracks tracks = TrackVideo(clip_, vo);
    std::string why;
    const PersonTrack* chosen = nullptr;
    try {
      chosen = by_id
                   ? &ChooseTrack(tracks.tracks, 0, clip_.frames() - 1, o.person_id, {-1, -1}, &why)
                   : &ChooseTrack(tracks.tracks, frame, frame, -1, o.person_seed, &why);
    } catch (const InputError& e) {
      throw InputError(flag, e.problem());
    }
    if (by_id) {
      why = "--person-id " + std::to_string(o.person_id);
    } else {
      why = "--person " + std::to_string(o.person_seed.x) + "," + std::to_string(o.person_seed.y) +
            " in frame " + std::to_string(frame) + why.substr(why.find(':'));
    }
    track_ = std::move(tracks.tracks[chosen - tracks.tracks.data()]);
    report->person_track = track_.id;
    report->person_why = why;
    report->person_first = track_.first;
    report->person_last = track_.last();
    report->people = static_cast<int>(tracks.tracks.size());
  }

  const ClipSource& clip_;
  cv::Mat background_;
  std::string from_;
  std::map<int, fs::path> paths_;
  PersonTrack track_;
};

bool IsBlank(const cv::Mat& image, const ClipRepairOptions& o) {
  cv::Scalar mean, spread;
  cv::meanStdDev(image, mean, spread);
  const double m = (mean[0] + mean[1] + mean[2]) / 3;
  const double s = std::max({spread[0], spread[1], spread[2]});
  return (m < o.blank_level && s < o.blank_spread) || s < 2;
}

// The frames found missing by `auto`.
std::vector<MissingFrame> FindMissing(const ClipSource& clip, const Masks& masks,
                                      const ClipRepairOptions& o) {
  const int n = clip.frames();
  std::vector<std::string> reason(n);
  for (int i = 0; i < n; ++i) {
    if (!clip.present(i)) reason[i] = "absent";
  }
  std::vector<double> area(n, 0), d_prev(n, -1), height(n, 0);
  std::vector<cv::Point2d> centre(n);
  std::vector<int> prev_of(n, -1);
  std::vector<bool> outside(n, false);  // before or after a tracked person
  ContourOptions co;
  co.points = o.repair.points;
  Eigen::MatrixXd last_histograms;
  int last = -1;
  clip.ForEach([&](int i, const cv::Mat& image) {
    if (IsBlank(image, o)) {
      reason[i] = "blank";
      return true;
    }
    if (!masks.has(i)) {
      reason[i] = "no mask";
      return true;
    }
    if (!masks.covers(i)) {
      outside[i] = true;
      return true;
    }
    const cv::Mat mask = masks.Of(i, image);
    area[i] = cv::countNonZero(mask);
    if (area[i] > 0) {
      const cv::Moments mo = cv::moments(mask, true);
      centre[i] = {mo.m10 / mo.m00, mo.m01 / mo.m00};
      height[i] = cv::boundingRect(mask).height;
    }
    if (area[i] < 30) {
      reason[i] = "no person";
      return true;
    }
    const Eigen::MatrixXd h =
        Describe(ExtractContour(mask, co, "frame " + std::to_string(i))).histograms;
    if (last >= 0) {
      d_prev[i] = ShapeDistanceFromHistograms(last_histograms, h);
      prev_of[i] = last;
    }
    last_histograms = h;
    last = i;
    return true;
  });
  // Areas against the clip's and the neighbours'.
  std::vector<int> seen;
  std::vector<double> areas, distances;
  for (int i = 0; i < n; ++i) {
    if (reason[i].empty() && !outside[i]) {
      seen.push_back(i);
      areas.push_back(area[i]);
      if (d_prev[i] >= 0) distances.push_back(d_prev[i]);
    }
  }
  const double clip_area = Median(areas);
  for (std::size_t k = 0; k < seen.size(); ++k) {
    const int i = seen[k];
    if (area[i] < o.min_area_fraction * clip_area) {
      reason[i] = "no person";
      continue;
    }
    std::vector<double> around;
    for (int j = static_cast<int>(k) - 3; j <= static_cast<int>(k) + 3; ++j) {
      if (j >= 0 && j < static_cast<int>(seen.size()) && j != static_cast<int>(k))
        around.push_back(area[seen[j]]);
    }
    const double local = Median(around);
    if (local > 0 && (area[i] > o.area_jump * local || area[i] * o.area_jump < local)) {
      reason[i] = "area jump";
    }
  }
  // A person far from where the neighbours either side put them (a frame
  // spliced in from elsewhere).
  std::vector<double> heights;
  for (int i : seen) heights.push_back(height[i]);
  const double clip_height = Median(heights);
  for (std::size_t k = 1; k + 1 < seen.size(); ++k) {
    const int a = seen[k - 1], i = seen[k], b = seen[k + 1];
    if (!reason[i].empty() || !reason[a].empty() || !reason[b].empty()) continue;
    const double w = static_cast<double>(i - a) / (b - a);
    const cv::Point2d expected = (1 - w) * centre[a] + w * centre[b];
    const double jump = cv::norm(centre[i] - expected);
    if (jump > o.position_jump * clip_height && jump > 2 * cv::norm(centre[b] - centre[a])) {
      reason[i] = "position jump";
    }
  }
  // A shape unlike both its neighbours.
  const double limit = std::max(0.15, o.shape_factor * Median(distances));
  for (std::size_t k = 0; k + 1 < seen.size(); ++k) {
    const int i = seen[k], next = seen[k + 1];
    if (!reason[i].empty() || d_prev[i] < 0 || prev_of[next] != i) continue;
    if (d_prev[i] > limit && d_prev[next] > limit) reason[i] = "shape outlier";
  }
  std::vector<MissingFrame> found;
  for (int i = 0; i < n; ++i) {
    if (!reason[i].empty()) found.push_back({i, reason[i]});
  }
  return found;
}

// What the good frames beside a gap show besides the person (anyone else,
// a moved object): their foreground against `background` outside the
// person's own mask, widened by a quarter of the person's height. A damaged
// frame keeps what lies there; anything else it shows that the frames
// beside it do not (a spliced-in copy of the person) is replaced.
cv::Mat BesidesThePerson(const GapContext& c, const cv::Mat& background) {
  cv::Mat out;
  for (const auto* side : {&c.before, &c.after}) {
    if (side->empty()) continue;
    const ClipFrame& f = side->front();
    cv::Mat person, other;
    const int height = std::max(1, cv::boundingRect(f.mask).height);
    cv::dilate(f.mask, person, cv::getStructuringElement(cv::MORPH_ELLIPSE, {15, 15}));
    other = ForegroundAgainst(f.image, background) & ~person;
    const int r = std::max(3, height / 4);
    cv::dilate(other, other, cv::getStructuringElement(cv::MORPH_ELLIPSE, {2 * r + 1, 2 * r + 1}));
    out = out.empty() ? other : (out | other);
  }
  return out;
}

// A damaged frame (present, not blank) repaired around the person only:
// the repaired frame inside the person's region (the repaired mask, the
// frame's own foreground against `background` that touches it, and any of
// its foreground that `besides` (BesidesThePerson) does not explain,
// widened by a few pixels and feathered), the frame as it is elsewhere.
cv::Mat KeepAroundPerson(const cv::Mat& damaged, const cv::Mat& repaired,
                         const cv::Mat& repaired_mask, const cv::Mat& background,
                         const cv::Mat& besides) {
  const cv::Rect box = cv::boundingRect(repaired_mask);
  const int reach = std::max(3, static_cast<int>(0.15 * box.height));
  cv::Mat near;
  cv::dilate(repaired_mask, near,
             cv::getStructuringElement(cv::MORPH_ELLIPSE, {2 * reach + 1, 2 * reach + 1}));
  // The frame's own foreground components that touch the person's
  // neighbourhood: the damaged silhouette, torn or not; against the
  // background shifted by the frame's median difference from it (a flicker
  // of the light is not foreground).
  cv::Mat shifted;
  cv::Scalar shift;
  {
    std::vector<int> diffs[3];
    for (int y = 0; y < damaged.rows; y += 3) {
      const cv::Vec3b* d = damaged.ptr<cv::Vec3b>(y);
      const cv::Vec3b* b = background.ptr<cv::Vec3b>(y);
      for (int x = 0; x < damaged.cols; x += 3) {
        for (int c = 0; c < 3; ++c) diffs[c].push_back(int{d[x][c]} - int{b[x][c]});
      }
    }
    for (int c = 0; c < 3; ++c) {
      auto mid = diffs[c].begin() + diffs[c].size() / 2;
      std::nth_element(diffs[c].begin(), mid, diffs[c].end());
      shift[c] = *mid;
    }
    cv::add(background, shift, shifted);
  }
  cv::Mat own = ForegroundAgainst(damaged, shifted), labels;
  const int count = cv::connectedComponents(own, labels, 8, CV_32S);
  // A component is replaced when it touches the person's neighbourhood,
  // or when the frames beside the gap show nothing there.
  std::vector<bool> touches(count, false), explained(count, false);
  for (int y = 0; y < labels.rows; ++y) {
    const int* l = labels.ptr<int>(y);
    const uchar* m = near.ptr<uchar>(y);
    const uchar* b = besides.empty() ? nullptr : besides.ptr<uchar>(y);
    for (int x = 0; x < labels.cols; ++x) {
      if (l[x] > 0 && m[x]) touches[l[x]] = true;
      if (l[x] > 0 && b != nullptr && b[x]) explained[l[x]] = true;
    }
  }
  cv::Mat region = repaired_mask.clone();
  for (int y = 0; y < labels.rows; ++y) {
    const int* l = labels.ptr<int>(y);
    uchar* r = region.ptr<uchar>(y);
    for (int x = 0; x < labels.cols; ++x) {
      if (l[x] > 0 && (touches[l[x]] || !explained[l[x]])) r[x] = 255;
    }
  }
  cv::dilate(region, region, cv::getStructuringElement(cv::MORPH_ELLIPSE, {11, 11}));
  cv::Mat alpha;
  region.convertTo(alpha, CV_32F, 1.0 / 255);
  cv::GaussianBlur(alpha, alpha, {0, 0}, 2.0);
  // Inside the region, the repaired frame's background in the frame's own
  // light (shifted as above); the person as repaired.
  cv::Mat out(damaged.size(), CV_8UC3);
  for (int y = 0; y < out.rows; ++y) {
    const float* a = alpha.ptr<float>(y);
    const cv::Vec3b* d = damaged.ptr<cv::Vec3b>(y);
    const cv::Vec3b* r = repaired.ptr<cv::Vec3b>(y);
    const uchar* p = repaired_mask.ptr<uchar>(y);
    cv::Vec3b* o = out.ptr<cv::Vec3b>(y);
    for (int x = 0; x < out.cols; ++x) {
      for (int c = 0; c < 3; ++c) {
        const double inside = p[x] ? r[x][c] : r[x][c] + shift[c];
        const double w = a[x];
        o[x][c] = cv::saturate_cast<uchar>(w * inside + (1 - w) * d[x][c]);
      }
    }
  }
  return out;
}

}  // namespace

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

void ClipRepairOptions::Check() const {
  repair.Check();
  CMOTION_CHECK(blank_level >= 0 && blank_spread >= 0) << "ClipRepairOptions blank";
  CMOTION_CHECK(min_area_fraction >= 0 && area_jump > 1 && shape_factor > 0)
      << "ClipRepairOptions auto thresholds";
  CMOTION_CHECK_GE(background_samples, 1) << "ClipRepairOptions.background_samples";
}

ClipRepairReport RepairClip(
    const ClipSource& clip, const RepairReference* reference, const ClipRepairOptions& options,
    const std::function<void(int, const cv::Mat&, const cv::Mat&, bool)>& sink,
    const std::function<void(int, int)>& progress) {
  options.Check();
  const int n = clip.frames();
  ClipRepairReport report;
  report.frames = n;

  const cv::Mat background = ClipMedian(clip, options.background_samples);

  std::vector<FrameSpan> named;
  if (options.missing != "auto") named = ParseMissing(options.missing, n);
  int person_frame = options.person_frame, longest_gap = 0;
  for (const FrameSpan& s : named) longest_gap = std::max(longest_gap, s.length());
  if (person_frame < 0) person_frame = named.empty() ? 0 : std::max(0, named.front().first - 1);
  const Masks masks(clip, options.masks, background, options, person_frame, longest_gap, &report);
  report.masks_from = masks.from();

  // The missing frames: given (and any absent from the clip), or found.
  std::vector<bool> missing(n, false);
  if (options.missing == "auto") {
    report.missing = FindMissing(clip, masks, options);
  } else {
    std::vector<bool> given(n, false);
    for (const FrameSpan& s : named) {
      for (int i = s.first; i <= s.last; ++i) given[i] = true;
      // A tracked person must be in the frames beside the gap.
      for (const int side : {s.first - 1, s.last + 1}) {
        if (side >= 0 && side < n && !masks.covers(side)) {
          throw InputError("--missing",
                           "frames " + std::to_string(s.first) + "-" + std::to_string(s.last) +
                               ": the person (track " + std::to_string(report.person_track) +
                               ", frames " + std::to_string(report.person_first) + "-" +
                               std::to_string(report.person_last) + ") is not in frame " +
                               std::to_string(side) + " beside them");
        }
      }
    }
    for (int i = 0; i < n; ++i) {
      if (given[i])
        report.missing.push_back({i, "given"});
      else if (!clip.present(i))
        report.missing.push_back({i, "absent"});
    }
  }
  for (const MissingFrame& f : report.missing) missing[f.index] = true;
  if (static_cast<int>(report.missing.size()) == n) {
    throw InputError("--missing",
                     "every frame of the clip would be missing: nothing to repair from");
  }
  std::vector<FrameSpan> gaps;
  for (int i = 0; i < n; ++i) {
    if (!missing[i]) continue;
    if (!gaps.empty() && gaps.back().last == i - 1)
      gaps.back().last = i;
    else
      gaps.push_back({i, i});
  }
  if (options.repair.method == RepairMethod::kPaper && reference != nullptr) {
    for (const FrameSpan& g : gaps) {
      const int need = static_cast<int>(std::ceil(options.repair.min_rate * (g.length() + 1))) + 1;
      if (reference->frames() < need) {
        throw InputError("--reference", "has " + std::to_string(reference->frames()) +
                                            " frames, too few for the gap " +
                                            std::to_string(g.first) + "-" + std::to_string(g.last) +
                                            " (at least " + std::to_string(need) + ")");
      }
    }
  }

  // Each gap's context: the good frames nearest it on each side; and, for
  // the gaps that want it (no reference, or one whose best span costs too
  // much: WantsOwnMotion), the runs of good frames on each side up to the
  // next missing one (the person's own motion as their reference), in a
  // second pass so that they are held only when needed.
  const bool self = reference == nullptr;
  // With no reference, a method that needs none fills the gaps from their
  // context alone; one that needs one takes the person's own motion.
  const bool reference_free = self && !NeedsReference(options.repair.method);
  const int sides = options.repair.context + 1;
  struct Wanted {
    std::size_t gap;
    bool before, context, run;
  };
  std::vector<GapContext> contexts(gaps.size());
  // The runs' frames held cropped to the person (a run is up to
  // self_window frames a side, for every gap that wants it: whole frames
  // would take gigabytes on a long clip), put back on one canvas, the union
  // of their boxes, when the gap is repaired.
  struct Crop {
    int index;
    cv::Rect box;
    cv::Mat image, mask;
  };
  std::vector<std::vector<Crop>> own_before(gaps.size()), own_after(gaps.size());
  auto crop = [](const ClipFrame& f) {
    cv::Rect box = cv::boundingRect(f.mask);
    const int pad = std::max(4, box.height / 10);
    box = cv::Rect(box.x - pad, box.y - pad, box.width + 2 * pad, box.height + 2 * pad) &
          cv::Rect(0, 0, f.mask.cols, f.mask.rows);
    if (box.area() == 0) box = cv::Rect(0, 0, 1, 1);
    return Crop{f.index, box, f.image(box).clone(), f.mask(box).clone()};
  };
  auto assemble = [](std::vector<Crop>* crops) {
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
  };
  // Gathers the wanted frames of the gaps marked in `which`: their context
  // frames (`context`) and their own motion's runs (`runs`).
  auto gather = [&](const std::vector<bool>& which, bool context, bool runs) {
    const int reach = runs ? std::max(sides, options.self_window) : sides;
    std::map<int, std::vector<Wanted>> wanted;
    for (std::size_t g = 0; g < gaps.size(); ++g) {
      if (!which[g]) continue;
      for (const int dir : {-1, +1}) {
        bool unbroken = true;
        int found = 0;
        for (int i = dir < 0 ? gaps[g].first - 1 : gaps[g].last + 1;
             i >= 0 && i < n && found < reach; i += dir) {
          if (missing[i]) {
            unbroken = false;
            continue;
          }
          const bool c = context && found < sides, r = runs && unbroken;
          if (c || r) wanted[i].push_back({g, dir < 0, c, r});
          ++found;
        }
      }
    }
    if (wanted.empty()) return;
    clip.ForEach([&](int i, const cv::Mat& image) {
      const auto it = wanted.find(i);
      if (it != wanted.end()) {
        const ClipFrame frame{i, image.clone(), masks.Of(i, image)};
        for (const Wanted& w : it->second) {
          if (w.context)
            (w.before ? contexts[w.gap].before : contexts[w.gap].after).push_back(frame);
          if (w.run) (w.before ? own_before[w.gap] : own_after[w.gap]).push_back(crop(frame));
        }
      }
      return i < wanted.rbegin()->first;
    });
  };
  for (std::size_t g = 0; g < gaps.size(); ++g) {
    contexts[g].gap = gaps[g];
    contexts[g].background = background;
  }
  gather(std::vector<bool>(gaps.size(), true), true, self && !reference_free);
  // Each frame's largest region is the person: say where another is as
  // large as a person could be beside it.
  if (masks.from() == "extracted") {
    std::set<int> several;
    for (const GapContext& c : contexts) {
      for (const auto* side : {&c.before, &c.after}) {
        if (side->empty()) continue;
        // The frame nearest the gap (gathered in clip order).
        const ClipFrame& f = side == &c.before ? side->back() : side->front();
        cv::Mat labels, stats, centroids;
        const int count = cv::connectedComponentsWithStats(ForegroundAgainst(f.image, background),
                                                           labels, stats, centroids, 8);
        std::vector<int> areas;
        for (int k = 1; k < count; ++k) areas.push_back(stats.at<int>(k, cv::CC_STAT_AREA));
        std::sort(areas.rbegin(), areas.rend());
        if (areas.size() >= 2 && areas[1] >= 150 && 3 * areas[1] >= areas[0])
          several.insert(f.index);
      }
    }
    report.several_people_at.assign(several.begin(), several.end());
  }
  // Before: nearest first (gathered in clip order).
  for (GapContext& c : contexts) std::reverse(c.before.begin(), c.before.end());
  std::vector<std::optional<GapResult>> results(gaps.size());
  std::vector<bool> wants_own(gaps.size(), false);
  // As many gaps as threads or more: the gaps repaired side by side, each
  // on one thread (a gap's synthesis is serial); fewer: one after another,
  // each search on every thread. The same results either way.
  const int workers = ThreadCount(options.repair.threads);
  const bool side_by_side = workers > 1 && static_cast<int>(gaps.size()) >= workers;
  RepairOptions one_thread = options.repair;
  one_thread.threads = 1;
  if (!self || reference_free) {
    ParallelFor(
        static_cast<int>(gaps.size()),
        [&](int g) {
          const RepairOptions& o = side_by_side ? one_thread : options.repair;
          results[g] = self ? RepairGap(contexts[g], o) : RepairGap(contexts[g], *reference, o);
        },
        side_by_side ? workers : 1);
  }
  for (std::size_t g = 0; g < gaps.size(); ++g) {
    wants_own[g] = !reference_free && WantsOwnMotion(self ? nullptr : &*results[g], options.repair);
  }
  if (!self && std::find(wants_own.begin(), wants_own.end(), true) != wants_own.end()) {
    gather(wants_own, false, true);
  }
  for (std::size_t g = 0; g < gaps.size(); ++g) {
    if (wants_own[g]) {
      const OwnMotion own{assemble(&own_before[g]), assemble(&own_after[g])};
      results[g] =
          RepairGapWithOwnMotion(contexts[g], own, self ? nullptr : &*results[g], options.repair);
    }
    report.gaps.push_back(std::move(*results[g]));
    results[g].reset();
  }
  // Only a gap with a frame present (damaged, not absent) keeps its own
  // picture around the person.
  std::vector<cv::Mat> besides(gaps.size());
  if (options.keep_damaged_background) {
    for (std::size_t g = 0; g < gaps.size(); ++g) {
      bool present = false;
      for (int i = gaps[g].first; i <= gaps[g].last && !present; ++i) present = clip.present(i);
      if (present) besides[g] = BesidesThePerson(contexts[g], background);
    }
  }
  contexts.clear();

  // Every frame to the sink, in order.
  std::size_t g = 0;
  int next = 0;
  // Frames next..end-1, all in gaps; `damaged` (may be null): frame end-1
  // as it is, kept outside the person (keep_damaged_background).
  auto emit_repaired_up_to = [&](int end, const cv::Mat* damaged = nullptr) {
    for (; next < end; ++next) {
      while (g < report.gaps.size() && report.gaps[g].gap.last < next) {
        report.gaps[g].frames.clear();
        report.gaps[g].masks.clear();
        ++g;
      }
      CMOTION_CHECK(g < report.gaps.size() && report.gaps[g].gap.first <= next);
      const int k = next - report.gaps[g].gap.first;
      const cv::Mat& mask = report.gaps[g].masks[k];
      if (damaged != nullptr && next == end - 1 && cv::countNonZero(mask) > 0) {
        sink(next,
             KeepAroundPerson(*damaged, report.gaps[g].frames[k], mask, background, besides[g]),
             mask, true);
      } else {
        sink(next, report.gaps[g].frames[k], mask, true);
      }
      if (progress) progress(next + 1, n);
    }
  };
  clip.ForEach([&](int i, const cv::Mat& image) {
    emit_repaired_up_to(i);
    if (missing[i]) {
      const bool keep = options.keep_damaged_background && !IsBlank(image, options);
      emit_repaired_up_to(i + 1, keep ? &image : nullptr);
    } else {
      sink(i, image, masks.Of(i, image), false);
      if (progress) progress(i + 1, n);
      next = i + 1;
    }
    return true;
  });
  emit_repaired_up_to(n);
  for (GapResult& r : report.gaps) r.frames.clear(), r.masks.clear();
  return report;
}

}  // namespace cmotion
