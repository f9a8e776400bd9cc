#include "cmotion/pipeline/repair/person_masks.h"

#include <algorithm>
#include <set>
#include <utility>

#include <opencv2/imgproc.hpp>

#include "cmotion/core/error.h"
#include "cmotion/io/frame_folder.h"
#include "cmotion/io/image_io.h"
#include "cmotion/pipeline/video_person.h"
#include "cmotion/segment/silhouettes.h"

namespace cmotion::repair {
namespace fs = std::filesystem;

bool PersonNamed(const ClipRepairOptions& o) {
  return o.person_id >= 0 || (o.person_seed.x >= 0 && o.person_seed.y >= 0);
}

PersonMasks::PersonMasks(const ClipSource& clip, const fs::path& folder, const cv::Mat& background,
                         const ClipRepairOptions& o, int person_frame, int longest_gap,
                         RepairReport* report)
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

cv::Mat PersonMasks::Of(int index, const cv::Mat& image) const {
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

void PersonMasks::Track(const ClipRepairOptions& o, int frame, int longest_gap,
                        RepairReport* report) {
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
    chosen = by_id ? &ChooseTrack(tracks.tracks, 0, clip_.frames() - 1, o.person_id, {-1, -1}, &why)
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

std::vector<int> SeveralPeopleAt(const std::vector<GapContext>& contexts,
                                 const cv::Mat& background) {
  std::set<int> several;
  for (const GapContext& c : contexts) {
    for (const auto* side : {&c.before, &c.after}) {
      if (side->empty()) continue;
      const ClipFrame& f = side->front();  // the frame nearest the gap
      cv::Mat labels, stats, centroids;
      const int count = cv::connectedComponentsWithStats(ForegroundAgainst(f.image, background),
                                                         labels, stats, centroids, 8);
      std::vector<int> areas;
      for (int k = 1; k < count; ++k) areas.push_back(stats.at<int>(k, cv::CC_STAT_AREA));
      std::sort(areas.rbegin(), areas.rend());
      if (areas.size() >= 2 && areas[1] >= 150 && 3 * areas[1] >= areas[0]) several.insert(f.index);
    }
  }
  return {several.begin(), several.end()};
}

}  // namespace cmotion::repair
