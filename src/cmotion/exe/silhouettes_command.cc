// cmotion silhouettes: people's masks from a static-camera video (or a
// folder of frames): a background model, the foreground of every frame,
// every person tracked, and one person (--track, --track-id, else the
// longest clean track) or all of them (--all) written out.
#include <filesystem>
#include <iostream>
#include <optional>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include "cmotion/core/error.h"
#include "cmotion/core/parallel.h"
#include "cmotion/core/progress.h"
#include "cmotion/exe/cli_util.h"
#include "cmotion/exe/commands.h"
#include "cmotion/exe/reference_input.h"
#include "cmotion/io/atomic_output.h"
#include "cmotion/io/frame_folder.h"
#include "cmotion/io/image_io.h"
#include "cmotion/io/video_io.h"
#include "cmotion/pipeline/video_person.h"

namespace cmotion {
namespace {

// A track's flaws as runs: [{"from", "to", "why"}].
nlohmann::json FlawRuns(const PersonTrack& t) {
  nlohmann::json runs = nlohmann::json::array();
  for (int i = t.first; i <= t.last(); ++i) {
    const std::string& why = t.at(i).flaw;
    if (why.empty()) continue;
    if (!runs.empty() && runs.back()["to"] == i - 1 && runs.back()["why"] == why)
      runs.back()["to"] = i;
    else
      runs.push_back({{"from", i}, {"to", i}, {"why", why}});
  }
  return runs;
}

nlohmann::json TrackJson(const PersonTrack& t) {
  const cv::Rect b = t.Box();
  const auto run = t.LongestCleanRun();
  return {{"id", t.id},
          {"first", t.first},
          {"last", t.last()},
          {"frames", t.frames.size()},
          {"clean", t.clean()},
          {"clean_frames", t.clean_frames()},
          {"longest_clean", {run.first, run.second}},
          {"box", {b.x, b.y, b.width, b.height}},
          {"flaws", FlawRuns(t)}};
}

cv::Scalar TrackColour(int id) {
  static const cv::Scalar kColours[] = {
      {230, 25, 75},  {60, 180, 75},  {255, 225, 25}, {0, 130, 200},  {245, 130, 48},
      {145, 30, 180}, {70, 240, 240}, {240, 50, 230}, {210, 245, 60}, {250, 190, 212}};
  return kColours[id % 10];
}

// Frame `i` with every track drawn over it: the mask tinted in the track's
// colour, its box (thin where not clean) and its id and flaw.
cv::Mat DrawTracks(const cv::Mat& frame, int i, const std::vector<PersonTrack>& tracks) {
  cv::Mat canvas = frame.clone();
  for (const PersonTrack& t : tracks) {
    if (i < t.first || i > t.last() || t.at(i).mask.empty()) continue;
    const TrackFrame& tf = t.at(i);
    const cv::Scalar c = TrackColour(t.id);
    cv::Mat roi = canvas(tf.box), tint(roi.size(), CV_8UC3, c);
    cv::Mat mixed;
    cv::addWeighted(roi, 0.5, tint, 0.5, 0, mixed);
    mixed.copyTo(roi, tf.mask);
    cv::rectangle(canvas, tf.box, c, tf.clean() ? 2 : 1);
    const std::string label = std::to_string(t.id) + (tf.clean() ? "" : " " + tf.flaw);
    cv::putText(canvas, label, tf.box.tl() + cv::Point(0, -3), cv::FONT_HERSHEY_SIMPLEX, 0.45, c, 1,
                cv::LINE_AA);
  }
  cv::putText(canvas, "frame " + std::to_string(i), cv::Point(8, 18), cv::FONT_HERSHEY_SIMPLEX, 0.5,
              cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  return canvas;
}

// The command's flags.
struct SilhouettesFlags {
  std::string input, output, method = "vibe", track, overlay, plate;
  int first = 0, last = -1, track_id = -1;
  bool quiet = false, force = false, all = false, list_only = false, full_frames = false;
  VideoTrackOptions video;
  cv::Point seed{-1, -1};
};

void DeclareFlags(CLI::App& app, SilhouettesFlags& f) {
  SilhouetteOptions& so = f.video.silhouettes;
  TrackAllOptions& to = f.video.tracks;
  app.add_option("--input", f.input, "video file or folder of frames")->required();
  app.add_option("--output", f.output, "output folder")->required();
  app.add_option("--method", f.method, "background model: median, mog2, knn or vibe")
      ->capture_default_str();
  app.add_option("--track", f.track, "X,Y: a point on the person in frame --from");
  app.add_option("--track-id", f.track_id, "the track to write (the ids of --all's tracks.json)");
  app.add_flag("--all", f.all,
               "write every person's track (masks and crops of the frames to their boxes) and "
               "tracks.json");
  app.add_flag("--list", f.list_only,
               "with --all: write tracks.json (and run.json) only, no track folders");
  app.add_flag("--full-frames", f.full_frames,
               "with --all: also each track's whole frames (frame_NNNN.png), the size of the "
               "video in every track's folder");
  app.add_option("--overlay", f.overlay, "also draw the tracks on the frames into this .mp4/.gif");
  app.add_option("--background", f.plate,
                 "a picture of the scene without people (a clean plate; median and vibe): a person "
                 "who stands still is then found too");
  app.add_option("--from", f.first, "first frame")->capture_default_str();
  app.add_option("--to", f.last, "last frame, inclusive (-1: the end)")->capture_default_str();
  app.add_option("--threshold", so.threshold,
                 "median: foreground difference, 0-255 (0: from the frame's noise)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 255.0));
  app.add_option("--min-area", to.min_area, "smallest person, pixels")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000000));
  app.add_option("--max-jump", to.max_jump, "largest move between frames, pixels")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_flag("--force", f.force, kForceHelp);
  app.add_flag("--quiet,-q", f.quiet, "no progress bar");
}

// The flags checked against each other and the options filled from them.
void CheckFlags(SilhouettesFlags& f) {
  if (!f.track.empty()) f.seed = ParsePoint(f.track, "--track");
  if (f.list_only && !f.all) throw InputError("--list", "goes with --all");
  if (f.full_frames && !f.all) throw InputError("--full-frames", "goes with --all");
  if (f.full_frames && f.list_only) {
    throw InputError("--full-frames", "writes track folders; leave out --list");
  }
  if (f.all && (f.seed.x >= 0 || f.track_id >= 0))
    throw InputError("--all", "writes every track; leave out --track and --track-id");
  if (f.first < 0) throw InputError("--from", "must be >= 0");
  f.video.silhouettes.method = BackgroundMethodByName(f.method);
  f.video.from = f.first;
  f.video.to = f.last;
  f.video.range_flag = f.last >= 0 ? "--to" : "--from";
  CheckOutputFolder(f.output, {f.input}, f.force);
  if (!f.overlay.empty()) {
    if (!IsVideoPath(f.overlay)) throw InputError("--overlay", "must name an .mp4, .avi or .gif");
    CheckOutputFile(f.overlay, {f.input}, f.force);
  }
}

std::string TrackFolderName(int id) {
  char name[32];
  std::snprintf(name, sizeof name, "track_%03d", id);
  return name;
}

// "crop_NNNN.png": frame NNNN inside a track's box there.
std::string CropName(int index) {
  char name[32];
  std::snprintf(name, sizeof name, "crop_%04d.png", index);
  return name;
}

// --all: every track's folder (its masks, at the video's frame numbers, the
// frames cropped to its boxes, the whole frames with --full-frames) and
// tracks.json; the overlay drawn in the same pass. Returns whether it was.
bool WriteAllTracks(const ClipSource& clip, const VideoTracks& tracks, const SilhouettesFlags& f,
                    OutputFolder& out, VideoWriter* writer, nlohmann::json& run) {
  nlohmann::json track_list = nlohmann::json::array();
  for (const PersonTrack& t : tracks.tracks) {
    nlohmann::json entry = TrackJson(t);
    nlohmann::json boxes = nlohmann::json::array();
    for (const TrackFrame& tf : t.frames)
      boxes.push_back({tf.box.x, tf.box.y, tf.box.width, tf.box.height});
    entry["boxes"] = boxes;  // per frame from `first`: where its crop_NNNN.png was cut
    track_list.push_back(entry);
  }
  int written = 0, total = 0;
  for (const PersonTrack& t : tracks.tracks) total += t.frames.size();
  Progress bar("writing", f.list_only ? 0 : total, f.quiet || f.list_only);
  if (!f.list_only) {
    for (const PersonTrack& t : tracks.tracks)
      std::filesystem::create_directory(out / TrackFolderName(t.id));
    clip.ForEach([&](int i, const cv::Mat& frame) {
      if (i < tracks.from) return true;
      for (const PersonTrack& t : tracks.tracks) {
        if (i < t.first || i > t.last() || t.at(i).mask.empty()) continue;
        const std::filesystem::path folder = out / TrackFolderName(t.id);
        WritePng(folder / MaskName(i), t.FullMask(i, clip.size()));
        WritePng(folder / CropName(i), frame(t.at(i).box));
        if (f.full_frames) WritePng(folder / FrameName(i), frame);
        bar.Update(++written);
      }
      if (writer != nullptr) writer->Write(DrawTracks(frame, i, tracks.tracks));
      return i < tracks.to;
    });
  }
  bar.Finish();
  const nlohmann::json doc = {{"tracks", track_list}};
  const std::string text = doc.dump(1) + "\n";
  WriteFileAtomically(out / "tracks.json", text.data(), text.size());
  run["tracks_file"] = "tracks.json";
  run["full_frames"] = f.full_frames;
  return !f.list_only;
}

// One person: their masks and frames numbered from 0, and run.json's
// account of the track and where it stopped.
void WriteOnePerson(const ClipSource& clip, const VideoTracks& tracks, const SilhouettesFlags& f,
                    OutputFolder& out, nlohmann::json& run) {
  const VideoPerson p = ChoosePerson(clip, tracks, f.track_id, f.seed);
  nlohmann::json areas = nlohmann::json::array();
  for (std::size_t k = 0; k < p.masks.size(); ++k) {
    WritePng(out / MaskName(static_cast<int>(k)), p.masks[k]);
    WritePng(out / FrameName(static_cast<int>(k)), p.frames[k]);
    areas.push_back(cv::countNonZero(p.masks[k]));
  }
  run["track"] = TrackJson(tracks.tracks[p.track_id]);
  run["chosen"] = p.why;
  run["first"] = p.first;
  run["last"] = p.last;
  run["frames"] = p.masks.size();
  // The first frame after the run where the person is not whole (-1: none).
  const PersonTrack& t = tracks.tracks[p.track_id];
  run["stopped_at"] = p.last < std::min(tracks.to, t.last()) ? p.last + 1 : -1;
  run["stopped_because"] =
      p.last < std::min(tracks.to, t.last()) ? t.at(p.last + 1).flaw : std::string();
  run["areas"] = areas;
}

// --all's account on stderr: each track's frames, longest clean run and
// where it is not one whole person, as runs of frames.
void PrintTracks(const VideoTracks& tracks, const std::string& output) {
  int clean25 = 0;
  for (const PersonTrack& t : tracks.tracks) {
    const auto r = t.LongestCleanRun();
    if (r.second - r.first + 1 >= 25) ++clean25;
  }
  for (const PersonTrack& t : tracks.tracks) {
    const auto r = t.LongestCleanRun();
    std::cerr << "  track " << t.id << ": frames " << t.first << "-" << t.last()
              << ", longest clean run " << r.first << "-" << r.second;
    const nlohmann::json flaws = FlawRuns(t);
    for (std::size_t k = 0; k < flaws.size() && k < 6; ++k) {
      std::cerr << (k == 0 ? "; not clean: " : ", ") << flaws[k]["why"].get<std::string>() << " "
                << flaws[k]["from"].get<int>() << "-" << flaws[k]["to"].get<int>();
    }
    if (flaws.size() > 6) std::cerr << ", ... (tracks.json)";
    std::cerr << "\n";
  }
  std::cerr << "cmotion silhouettes: " << tracks.tracks.size() << " tracks (" << clean25
            << " with 25 or more clean frames in a row) -> " << output << "\n";
}

// What was written, on stderr (the summary unless --quiet; the warning of a
// person who stops being whole always).
void Report(const VideoTracks& tracks, const SilhouettesFlags& f, const nlohmann::json& run) {
  if (!f.quiet && f.all) PrintTracks(tracks, f.output);
  if (!f.quiet && !f.all) {
    std::cerr << "cmotion silhouettes: track " << run["track"]["id"] << ", frames " << run["first"]
              << "-" << run["last"] << " -> " << f.output << "\n";
  }
  if (!f.all && run["stopped_at"] != -1) {
    std::cerr << "cmotion silhouettes: warning: the person is not whole from frame "
              << run["stopped_at"].get<int>() << " (" << run["stopped_because"].get<std::string>()
              << "); stopped there\n";
  }
}

}  // namespace

int RunSilhouettes(int argc, char** argv) {
  CLI::App app(
      "Extract people's silhouettes from a static-camera video or frame folder. Every person is "
      "tracked; one is written (--track X,Y: from frame --from to its first flaw; --track-id N, "
      "else the longest clean track: its longest clean run; mask_NNNN.png and frame_NNNN.png "
      "numbered from 0 at the run's first frame) or all of them (--all: track_NNN/ with "
      "mask_NNNN.png and crop_NNNN.png, the frame inside the track's box, at the video's frame "
      "numbers, and tracks.json).",
      "cmotion silhouettes");
  SilhouettesFlags f;
  DeclareFlags(app, f);
  int exit_code = 0;
  if (ParseOrExit(app, argc, argv, &exit_code)) return exit_code;
  CheckFlags(f);

  const ClipSource clip(f.input, ThreadCount() > 1);
  if (clip.frames() < 2) throw InputError(f.input, "needs at least two frames");
  SilhouetteOptions& so = f.video.silhouettes;
  if (!f.plate.empty()) so.background = ReadPlate(f.plate, "--background", so.method, clip.size());
  const int to_frame = f.last < 0 ? clip.frames() - 1 : f.last;
  Progress seg_bar("silhouettes", std::max(1, to_frame - f.first + 1), f.quiet);
  const VideoTracks tracks =
      TrackVideo(clip, f.video, [&](int done, int) { seg_bar.Update(done); });
  seg_bar.Finish();

  nlohmann::json run = {{"command", "silhouettes"}, {"input", f.input},
                        {"method", f.method},       {"from", tracks.from},
                        {"to", tracks.to},          {"tracks", tracks.tracks.size()}};
  OutputFolder out(f.output, {f.input}, f.force);
  std::optional<VideoWriter> writer;
  if (!f.overlay.empty())
    writer.emplace(f.overlay, tracks.fps, std::vector<std::filesystem::path>{f.input}, f.force);
  bool overlay_done = false;  // drawn in the pass that writes the tracks
  if (f.all) {
    overlay_done = WriteAllTracks(clip, tracks, f, out, writer ? &*writer : nullptr, run);
  } else {
    WriteOnePerson(clip, tracks, f, out, run);
  }
  if (writer) {
    if (!overlay_done) {
      clip.ForEach([&](int i, const cv::Mat& frame) {
        if (i >= tracks.from) writer->Write(DrawTracks(frame, i, tracks.tracks));
        return i < tracks.to;
      });
    }
    writer->Finish();
    run["overlay"] = f.overlay;
  }
  const std::string text = run.dump(1) + "\n";
  WriteFileAtomically(out / "run.json", text.data(), text.size());
  out.Commit();
  Report(tracks, f, run);
  return 0;
}

}  // namespace cmotion
