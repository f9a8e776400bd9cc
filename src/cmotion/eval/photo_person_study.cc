#include "cmotion/eval/photo_person_study.h"

#include <algorithm>

#include <opencv2/imgproc.hpp>

#include "cmotion/core/check.h"
#include "cmotion/puppet/motion.h"
#include "cmotion/puppet/sequence.h"
#include "cmotion/segment/photo_person.h"

namespace cmotion {
namespace {

double MaskIou(const cv::Mat& a, const cv::Mat& b) {
  const double u = cv::countNonZero(a | b);
  return u > 0 ? cv::countNonZero(a & b) / u : 1;
}

double BoxIou(const cv::Rect& a, const cv::Rect& b) {
  const double i = (a & b).area();
  return i / (a.area() + b.area() - i);
}

}  // namespace

PhotoPersonStudy MeasurePhotoPerson(const PhotoPersonStudyOptions& options) {
  CMOTION_CHECK(!options.backgrounds.empty());
  const std::vector<std::string> motions =
      options.motions.empty() ? puppet::MotionNames() : options.motions;
  const std::vector<std::vector<std::string>> sets = {
      {"hog"}, {"fullbody"}, {"upperbody"}, {"face"}, DetectOptions().detectors};
  PhotoPersonStudy study;
  for (const std::vector<std::string>& set : sets) {
    PhotoPersonStudyRow row;
    row.detectors = set.size() == 1 ? set[0] : "all";
    study.rows.push_back(row);
  }
  std::vector<double> cut_sums(sets.size(), 0);
  double box_sum = 0;
  for (std::size_t b = 0; b < options.backgrounds.size(); ++b) {
    const cv::Mat& background = options.backgrounds[b];
    for (const std::string& motion : motions) {
      for (const std::string& body : options.bodies) {
        for (double height : options.heights) {
          puppet::SequenceOptions so;
          so.motion = motion;
          so.body = puppet::BodyPreset(body);
          so.frames = options.frame + 1;
          so.render.size = background.size();
          so.render.background = puppet::Background::kTransparent;
          so.adult_stature_px = height * background.rows;
          so.ground_y = 0.5 * background.rows + 0.5 * height * background.rows;
          so.start_x = 0.5 * background.cols;
          so.timing.travel = 0;
          const puppet::Sequence seq = puppet::GenerateSequence(so);
          cv::Mat rgba, truth;
          puppet::RenderPose(seq.poses[options.frame], so.render, &rgba, &truth);
          const cv::Rect tbox = cv::boundingRect(truth);
          if (tbox.area() == 0) continue;
          cv::Mat photo = background.clone(), bgr;
          cv::cvtColor(rgba, bgr, cv::COLOR_BGRA2BGR);
          bgr.copyTo(photo, truth);
          ++study.cases;
          // GrabCut from the true box with a margin of a tenth.
          const cv::Rect margin(tbox.x - tbox.width / 10, tbox.y - tbox.height / 10,
                                tbox.width * 6 / 5, tbox.height * 6 / 5);
          const PersonCut boxed = CutPerson(photo, margin);
          const double bi = boxed.mask.empty() ? 0 : MaskIou(boxed.mask, truth);
          if (boxed.mask.empty()) ++study.box_cut_refused;
          box_sum += bi;
          study.box_cut_worst = std::min(study.box_cut_worst, bi);
          for (std::size_t s = 0; s < sets.size(); ++s) {
            DetectOptions d;
            d.detectors = sets[s];
            PhotoPersonStudyRow& row = study.rows[s];
            ++row.cases;
            const std::vector<PersonDetection> people = DetectPeople(photo, d);
            const auto hit =
                std::find_if(people.begin(), people.end(),
                             [&](const PersonDetection& p) { return BoxIou(p.box, tbox) > 0.3; });
            if (hit == people.end()) continue;
            ++row.found;
            // The chain as animate runs it: the largest plausible cut.
            double iou = 0;
            for (const PersonDetection& p : people) {
              const PersonCut cut = CutPerson(photo, p.box);
              if (cut.mask.empty()) continue;
              iou = MaskIou(cut.mask, truth);
              break;
            }
            cut_sums[s] += iou;
            row.worst_cut = std::min(row.worst_cut, iou);
          }
        }
      }
    }
  }
  for (std::size_t s = 0; s < sets.size(); ++s) {
    PhotoPersonStudyRow& row = study.rows[s];
    row.cut_iou = row.found > 0 ? cut_sums[s] / row.found : 0;
    if (row.found == 0) row.worst_cut = 0;
  }
  study.box_cut_iou = study.cases > 0 ? box_sum / study.cases : 0;
  return study;
}

}  // namespace cmotion
