#include "cmotion/exe/reference_input.h"

#include <filesystem>
#include <iostream>
#include <regex>

#include "cmotion/core/error.h"
#include "cmotion/core/parallel.h"
#include "cmotion/core/progress.h"
#include "cmotion/exe/cli_util.h"
#include "cmotion/io/frame_folder.h"
#include "cmotion/io/image_io.h"
#include "cmotion/io/video_io.h"
#include "cmotion/pipeline/video_person.h"

namespace cmotion {
namespace {

bool HoldsMasks(const std::filesystem::path& folder) {
  static const std::regex kMask(R"(mask_\d+\.png)");
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(folder, ec)) {
    if (std::regex_match(e.path().filename().string(), kMask)) return true;
  }
  return false;
}

}  // namespace

cv::Mat ReadPlate(const std::string& path, const std::string& flag, BackgroundMethod method,
                  cv::Size size) {
  if (method != BackgroundMethod::kMedian && method != BackgroundMethod::kVibe)
    throw InputError(flag, "works with the median or vibe background model");
  const cv::Mat plate = AsBgr(ReadImage(path));
  CheckSameSize(plate, size, path, "the video's frames");
  return plate;
}

void AddReferenceFlags(CLI::App& app, ReferenceFlags* flags) {
  app.add_option("--reference-range", flags->range,
                 "A-B: the reference video's frames to use (inclusive, 0-based; default: all)");
  app.add_option("--track", flags->track,
                 "X,Y: a point on the reference video's person in the range's first frame "
                 "(default: the person tracked cleanly the longest)");
  app.add_option("--track-id", flags->track_id,
                 "the reference video's person by track id (as `cmotion silhouettes --all` "
                 "numbers them)");
  app.add_option("--segmentation", flags->segmentation,
                 "the reference video's background model: median, mog2, knn or vibe")
      ->capture_default_str();
  app.add_option("--reference-background", flags->plate,
                 "a picture of the reference video's scene without people (a clean plate): a "
                 "person who stands still is then found too (median and vibe)");
}

ReferenceImages ReferenceMotion::Images() const {
  if (!images.empty()) return HeldImages(images);
  if (image_files.empty()) return {};
  const cv::Size size = masks.frame_size();
  return {static_cast<int>(image_files.size()),
          [this, size](int i) { return ReadImageOfSize(image_files[i], size); }};
}

ReferenceMotion LoadReference(const std::string& path, const ReferenceFlags& flags,
                              ColourFrames colours, bool quiet, int threads) {
  const bool with_images = colours != ColourFrames::kNone;
  ReferenceMotion out;
  const bool video = IsVideoPath(path);
  if (!video && !std::filesystem::is_directory(path)) {
    if (!std::filesystem::exists(path)) throw InputError(path, "does not exist");
    throw InputError(path, "is neither a folder nor a video file cmotion reads");
  }
  if (!video && HoldsMasks(path)) {
    if (!flags.range.empty() || !flags.track.empty() || flags.track_id >= 0) {
      throw InputError(!flags.range.empty()   ? "--reference-range"
                       : !flags.track.empty() ? "--track"
                                              : "--track-id",
                       "applies to a reference video or a folder of frames without masks; " + path +
                           " holds masks");
    }
    MaskSequence ref = ReadMaskFolder(path, colours, threads, &out.masks);
    out.images = std::move(ref.images);
    out.image_files = std::move(ref.image_files);
    out.info = {{"from", "masks"}};
    return out;
  }
  VideoTrackOptions vo;
  vo.silhouettes.method = BackgroundMethodByName(flags.segmentation);
  if (!flags.range.empty()) {
    static const std::regex kRange(R"((\d+)-(\d+))");
    std::smatch m;
    if (!std::regex_match(flags.range, m, kRange))
      throw InputError("--reference-range", "expected A-B (inclusive, 0-based frames)");
    vo.from = std::stoi(m[1]);
    vo.to = std::stoi(m[2]);
    if (vo.from > vo.to) throw InputError("--reference-range", "A-B is reversed");
  }
  cv::Point seed(-1, -1);
  if (!flags.track.empty()) seed = ParsePoint(flags.track, "--track");
  if (seed.x >= 0 && flags.track_id >= 0)
    throw InputError("--track", "give --track or --track-id, not both");
  const ClipSource clip(path, ThreadCount(threads) > 1);
  if (!flags.plate.empty()) {
    vo.silhouettes.background =
        ReadPlate(flags.plate, "--reference-background", vo.silhouettes.method, clip.size());
  }
  if (seed.x >= 0 && !seed.inside(cv::Rect(cv::Point(), clip.size()))) {
    throw InputError("--track", "point is outside the " + std::to_string(clip.size().width) + "x" +
                                    std::to_string(clip.size().height) + " frames");
  }
  const int to = vo.to < 0 ? clip.frames() - 1 : vo.to;
  Progress bar("reference", std::max(1, to - vo.from + 1), quiet);
  const VideoTracks tracks = TrackVideo(clip, vo, [&](int done, int) { bar.Update(done); });
  bar.Finish();
  VideoPerson p = ChoosePerson(clip, tracks, flags.track_id, seed, 2);
  out.masks = CroppedMasks(p.masks);
  p.masks.clear();
  if (with_images) out.images = std::move(p.frames);
  nlohmann::json flaws = nlohmann::json::array();
  for (const auto& [frame, why] : p.flaws) flaws.push_back({frame, why});
  out.info = {{"from", "extracted"},       {"segmentation", flags.segmentation},
              {"background", flags.plate}, {"range", {tracks.from, tracks.to}},
              {"tracks", p.tracks},        {"track_id", p.track_id},
              {"chosen", p.why},           {"frames", {p.first, p.last}},
              {"flaws_in_range", flaws}};
  if (!quiet) {
    std::cerr << "cmotion: reference: track " << p.track_id << " of " << p.tracks << " (" << p.why
              << "), frames " << p.first << "-" << p.last << "\n";
  }
  return out;
}

}  // namespace cmotion
