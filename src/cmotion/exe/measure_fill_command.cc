// cmotion measure fill: the hole a person leaves in a photo, filled, against
// what is truly behind them. The figure generator's people (every motion,
// several frames and bodies) cut out of its textured scene, and out of
// real photos given with --backgrounds (their masks as the holes); PSNR of
// each fill inside the hole, and its time.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

#include <CLI/CLI.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/photo.hpp>
#include <opencv2/xphoto/inpainting.hpp>

#include "cmotion/core/error.h"
#include "cmotion/eval/metrics.h"
#include "cmotion/exe/cli_util.h"
#include "cmotion/exe/commands.h"
#include "cmotion/io/image_io.h"
#include "cmotion/pipeline/animate.h"
#include "cmotion/puppet/motion.h"
#include "cmotion/puppet/puppet.h"
#include "cmotion/puppet/sequence.h"
#include "cmotion/render/fill.h"

namespace cmotion {
int RunMeasureFill(int argc, char** argv) {
  CLI::App app(
      "The background behind a person: figure-generator people cut out of their textured scene "
      "(and out of each --backgrounds photo), the hole (the mask widened as animate widens it) "
      "filled by cv::inpaint (Telea, Navier-Stokes), OpenCV contrib's FSR and cmotion's exemplar "
      "fill; PSNR inside the hole against the true background, and seconds per fill.",
      "cmotion measure fill");
  std::vector<std::string> backgrounds;
  std::vector<std::string> motions = puppet::MotionNames();
  std::string size_text = "556x818";
  bool fsr = true;
  app.add_option("--backgrounds", backgrounds, "photos to cut the figures out of, comma-separated")
      ->delimiter(',');
  app.add_option("--motions", motions, "motions (default: all)")
      ->delimiter(',')
      ->check(CLI::IsMember(puppet::MotionNames()));
  app.add_option("--size", size_text, "canvas WIDTHxHEIGHT")->capture_default_str();
  app.add_flag("!--no-fsr", fsr, "leave out the (slow) FSR fill");
  int exit_code = 0;
  if (ParseOrExit(app, argc, argv, &exit_code)) return exit_code;
  const cv::Size size = ParseSize(size_text, "--size");

  puppet::SequenceOptions sequence;
  sequence.render.size = size;
  sequence.frames = 24;
  std::vector<std::pair<std::string, cv::Mat>> scenes = {
      {"figure scene", puppet::RenderBackground(sequence.render)}};
  for (const std::string& b : backgrounds) {
    cv::Mat photo = AsBgr(ReadImage(b)), resized;
    cv::resize(photo, resized, size, 0, 0, cv::INTER_AREA);
    scenes.emplace_back(b, resized);
  }
  std::vector<cv::Mat> holes;
  for (const std::string& motion : motions) {
    for (const char* body : {"adult", "stocky"}) {
      sequence.motion = motion;
      sequence.body = puppet::BodyPreset(body);
      const puppet::RenderedSequence rendered = RenderSequence(sequence, true);
      for (int f : {0, 12}) holes.push_back(rendered.masks[static_cast<size_t>(f)]);
    }
  }
  const std::vector<std::string> methods =
      fsr ? std::vector<std::string>{"telea", "navier-stokes", "fsr-fast", "exemplar"}
          : std::vector<std::string>{"telea", "navier-stokes", "exemplar"};
  std::printf("%zu holes (%zu motions x 2 bodies x 2 frames) at %dx%d\n", holes.size(),
              motions.size(), size.width, size.height);
  std::printf("%-28s", "scene");
  for (const std::string& m : methods) std::printf(" %13s", m.c_str());
  std::printf("   (PSNR dB inside the hole; mean seconds)\n");
  for (const auto& [name, truth] : scenes) {
    std::map<std::string, double> psnr, seconds;
    for (const cv::Mat& person : holes) {
      cv::Mat hole;
      cv::dilate(person, hole, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(9, 9)));
      cv::Mat cut = truth.clone();
      cut.setTo(cv::Scalar::all(0), hole);
      for (const std::string& m : methods) {
        const auto t0 = std::chrono::steady_clock::now();
        cv::Mat out;
        if (m == "telea") {
          cv::inpaint(cut, hole, out, 5, cv::INPAINT_TELEA);
        } else if (m == "navier-stokes") {
          cv::inpaint(cut, hole, out, 5, cv::INPAINT_NS);
        } else if (m == "fsr-fast") {
          cv::xphoto::inpaint(cut, hole == 0, out, cv::xphoto::INPAINT_FSR_FAST);
        } else {
          out = FillHole(cut, hole);
        }
        seconds[m] += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() /
                      static_cast<double>(holes.size());
        psnr[m] += PsnrInside(out, truth, hole) / static_cast<double>(holes.size());
      }
    }
    std::printf("%-28.28s", std::filesystem::path(name).filename().string().c_str());
    for (const std::string& m : methods) std::printf(" %6.2f %5.2fs", psnr[m], seconds[m]);
    std::printf("\n");
  }
  return 0;
}

}  // namespace cmotion
