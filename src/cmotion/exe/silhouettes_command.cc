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

}  // namespace

int RunSilhouettes(int argc, char** argv) {
  CLI::App app(
      "Extract people's silhouettes from a static-camera video or frame folder. Every person is "
      "tracked; one is written (--track X,Y: from frame --from to its first flaw; --track-id N, "
      "else the longest clean track: its longest clean run; mask_NNNN.png and frame_NNNN.png "
      "numbered from 0 at the run's first frame) or all of them "
      "(--all: track_NNN/ at the video's frame numbers, and tracks.json).",
      "cmotion silhouettes");
  std::string input, output, method = "vibe", track, overlay;
  int first = 0, last = -1, track_id = -1;
  bool quiet = false, force = false, all = false, list_only = false;
  VideoTrackOptions vo;
  SilhouetteOptions& so = vo.silhouettes;
  TrackAllOptions& to = vo.tracks;
  app.add_option("--input", input, "video file or folder of frames")->required();
  app.add_option("--output", output, "output folder")->required();
  app.add_option("--method", method, "background model: median, mog2, knn or vibe")
      ->capture_default_str();
  app.add_option("--track", track, "X,Y: a point on the person in frame --from");
  app.add_option("--track-id", track_id, "the track to write (the ids of --all's tracks.json)");
  app.add_flag("--all", all, "write every person's track and tracks.json");
  app.add_flag("--list", list_only,
               "with --all: write tracks.json (and run.json) only, no track folders");
  app.add_option("--overlay", overlay, "also draw the tracks on the frames into this .mp4/.gif");
  std::string plate;
  app.add_option("--background", plate,
                 "a picture of the scene without people (a clean plate; median and vibe): a person "
                 "who stands still is then found too");
  app.add_option("--from", first, "first frame")->capture_default_str();
  app.add_option("--to", last, "last frame, inclusive (-1: the end)")->capture_default_str();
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
  app.add_flag("--force", force,
               "replace an existing output folder even if it holds files cmotion did not write");
  app.add_flag("--quiet,-q", quiet, "no progress bar");
  int exit_code = 0;
  if (ParseOrExit(app, argc, argv, &exit_code)) return exit_code;
  cv::Point seed(-1, -1);
  if (!track.empty()) seed = ParsePoint(track, "--track");
  if (list_only && !all) throw InputError("--list", "goes with --all");
  if (all && (seed.x >= 0 || track_id >= 0))
    throw InputError("--all", "writes every track; leave out --track and --track-id");
  if (first < 0) throw InputError("--from", "must be >= 0");
  so.method = BackgroundMethodByName(method);
  vo.from = first;
  vo.to = last;
  vo.range_flag = last >= 0 ? "--to" : "--from";
  CheckOutputFolder(output, {input}, force);
  if (!overlay.empty()) {
    if (!IsVideoPath(overlay)) throw InputError("--overlay", "must name an .mp4, .avi or .gif");
    CheckOutputFile(overlay, {input});
  }

  const ClipSource clip(input, ThreadCount() > 1);
  if (clip.frames() < 2) throw InputError(input, "needs at least two frames");
  if (!plate.empty()) so.background = ReadPlate(plate, "--background", so.method, clip.size());
  const int to_frame = last < 0 ? clip.frames() - 1 : last;
  Progress seg_bar("silhouettes", std::max(1, to_frame - first + 1), quiet);
  const VideoTracks tracks = TrackVideo(clip, vo, [&](int done, int) { seg_bar.Update(done); });
  seg_bar.Finish();

  nlohmann::json run = {{"command", "silhouettes"}, {"input", input},
                        {"method", method},         {"from", tracks.from},
                        {"to", tracks.to},          {"tracks", tracks.tracks.size()}};
  OutputFolder out(output, {input}, force);
  std::optional<VideoWriter> writer;
  if (!overlay.empty())
    writer.emplace(overlay, tracks.fps, std::vector<std::filesystem::path>{input});
  bool overlay_done = false;  // drawn in the pass that writes the tracks
  if (all) {
    nlohmann::json track_list = nlohmann::json::array();
    for (const PersonTrack& t : tracks.tracks) track_list.push_back(TrackJson(t));
    int written = 0, total = 0;
    for (const PersonTrack& t : tracks.tracks) total += t.frames.size();
    Progress bar("writing", list_only ? 0 : total, quiet || list_only);
    for (const PersonTrack& t : tracks.tracks) {
      char name[32];
      std::snprintf(name, sizeof name, "track_%03d", t.id);
      if (!list_only) std::filesystem::create_directory(out / name);
    }
    if (!list_only)
      clip.ForEach([&](int i, const cv::Mat& f) {
        if (i < tracks.from) return true;
        for (const PersonTrack& t : tracks.tracks) {
          if (i < t.first || i > t.last() || t.at(i).mask.empty()) continue;
          char name[32];
          std::snprintf(name, sizeof name, "track_%03d", t.id);
          WritePng(out / name / MaskName(i), t.FullMask(i, clip.size()));
          WritePng(out / name / FrameName(i), f);
          bar.Update(++written);
        }
        if (writer) writer->Write(DrawTracks(f, i, tracks.tracks));
        return i < tracks.to;
      });
    overlay_done = !list_only;
    bar.Finish();
    const nlohmann::json doc = {{"tracks", track_list}};
    const std::string text = doc.dump(1) + "\n";
    WriteFileAtomically(out / "tracks.json", text.data(), text.size());
    run["tracks_file"] = "tracks.json";
  } else {
    const VideoPerson p = ChoosePerson(clip, tracks, track_id, seed);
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
  if (writer) {
    if (!overlay_done) {
      clip.ForEach([&](int i, const cv::Mat& f) {
        if (i >= tracks.from) writer->Write(DrawTracks(f, i, tracks.tracks));
        return i < tracks.to;
      });
    }
    writer->Finish();
    run["overlay"] = overlay;
  }
  const std::string text = run.dump(1) + "\n";
  WriteFileAtomically(out / "run.json", text.data(), text.size());
  out.Commit();
  if (!quiet) {
    if (all) {
      int clean25 = 0;
      for (const PersonTrack& t : tracks.tracks) {
        const auto r = t.LongestCleanRun();
        if (r.second - r.first + 1 >= 25) ++clean25;
      }
      // Where each track is not one whole person, as runs of frames.
      for (const PersonTrack& t : tracks.tracks) {
        const auto r = t.LongestCleanRun();
        std::cerr << "  track " << t.id << ": frames " << t.first << "-" << t.last()
                  << ", longest clean run " << r.first << "-" << r.second;
        const nlohmann::json flaws = FlawRuns(t);
        for (std::size_t k = 0; k < flaws.size() && k < 6; ++k) {
          std::cerr << (k == 0 ? "; not clean: " : ", ") << flaws[k]["why"].get<std::string>()
                    << " " << flaws[k]["from"].get<int>() << "-" << flaws[k]["to"].get<int>();
        }
        if (flaws.size() > 6) std::cerr << ", ... (tracks.json)";
        std::cerr << "\n";
      }
      std::cerr << "cmotion silhouettes: " << tracks.tracks.size() << " tracks (" << clean25
                << " with 25 or more clean frames in a row) -> " << output << "\n";
    } else {
      std::cerr << "cmotion silhouettes: track " << run["track"]["id"] << ", frames "
                << run["first"] << "-" << run["last"] << " -> " << output << "\n";
    }
  }
  if (!all && run["stopped_at"] != -1) {
    std::cerr << "cmotion silhouettes: warning: the person is not whole from frame "
              << run["stopped_at"].get<int>() << " (" << run["stopped_because"].get<std::string>()
              << "); stopped there\n";
  }
  return 0;
}

}  // namespace cmotion
