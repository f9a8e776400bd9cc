// cmotion measure photo: the person-in-a-photo finder (detectors, then
// GrabCut) on figure-generator people pasted over real photos, and on real
// photos of people listed by the user (found or not, and where).
#include <cstdio>
#include <iostream>

#include <CLI/CLI.hpp>

#include "cmotion/core/error.h"
#include "cmotion/eval/photo_person_study.h"
#include "cmotion/exe/cli_util.h"
#include "cmotion/exe/commands.h"
#include "cmotion/io/image_io.h"
#include "cmotion/puppet/motion.h"
#include "cmotion/segment/photo_person.h"

namespace cmotion {

int RunMeasurePhoto(int argc, char** argv) {
  CLI::App app(
      "The photo person finder: figure-generator people (every motion, several bodies, half and "
      "four fifths of the photo's height) pasted over --backgrounds; per detector, how often it "
      "finds them and the IoU of the mask cut out of what it found; GrabCut's IoU from the true "
      "box with a 10% margin. Then each --photos image: who is found, by what, and the cut.",
      "cmotion measure photo");
  std::vector<std::string> backgrounds, photos;
  PhotoPersonStudyOptions options;
  app.add_option("--backgrounds", backgrounds, "photos without people, comma-separated")
      ->delimiter(',')
      ->required();
  app.add_option("--photos", photos, "real photos of people, comma-separated")->delimiter(',');
  app.add_option("--motions", options.motions, "motions (default: all)")
      ->delimiter(',')
      ->check(CLI::IsMember(puppet::MotionNames()));
  int exit_code = 0;
  if (ParseOrExit(app, argc, argv, &exit_code)) return exit_code;
  for (const std::string& b : backgrounds) {
    options.backgrounds.push_back(AsBgr(ReadImage(b)));
  }
  const PhotoPersonStudy study = MeasurePhotoPerson(options);
  std::printf("%d figure photos (%zu backgrounds)\n", study.cases, backgrounds.size());
  std::printf("GrabCut from the true box + 10%%: IoU mean %.4f, worst %.4f, refused %d\n",
              study.box_cut_iou, study.box_cut_worst, study.box_cut_refused);
  std::printf("%-10s %6s %8s %9s\n", "detectors", "found", "cut IoU", "worst");
  for (const PhotoPersonStudyRow& r : study.rows) {
    std::printf("%-10s %3d/%-3d %8.4f %9.4f\n", r.detectors.c_str(), r.found, r.cases, r.cut_iou,
                r.worst_cut);
  }
  for (const std::string& p : photos) {
    const cv::Mat image = AsBgr(ReadImage(p));
    const std::vector<PersonDetection> people = DetectPeople(image);
    std::printf("%s: %zu found", p.c_str(), people.size());
    for (const PersonDetection& d : people) {
      std::printf(" %s[%d,%d,%d,%d]", d.detector.c_str(), d.box.x, d.box.y, d.box.width,
                  d.box.height);
    }
    for (const PersonDetection& d : people) {
      const PersonCut cut = CutPerson(image, d.box);
      if (cut.mask.empty()) continue;
      std::printf("; cut from %s: %.0f%% of its box, %d iterations", d.detector.c_str(),
                  100 * cut.box_share, cut.iterations);
      break;
    }
    std::printf("\n");
  }
  return 0;
}

}  // namespace cmotion
