#include "cmotion/segment/photo_person.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "cmotion/core/error.h"
#include "cmotion/puppet/sequence.h"

namespace cmotion {
namespace {

double Iou(const cv::Mat& a, const cv::Mat& b) {
  return static_cast<double>(cv::countNonZero(a & b)) / cv::countNonZero(a | b);
}

// The adult waving, frame 10, on the generator's textured scene.
struct Photo {
  cv::Mat image, truth;
};
Photo Waving() {
  puppet::SequenceOptions o;
  o.motion = "wave";
  o.frames = 11;
  o.render.size = cv::Size(540, 450);
  const puppet::Sequence seq = puppet::GenerateSequence(o);
  Photo p;
  puppet::RenderPose(seq.poses[10], o.render, &p.image, &p.truth);
  return p;
}

TEST(PhotoPerson, GrabCutInABoxWithAMarginCutsThePersonOut) {
  const Photo p = Waving();
  const cv::Rect t = cv::boundingRect(p.truth);
  const cv::Rect box(t.x - t.width / 10, t.y - t.height / 10, t.width * 6 / 5, t.height * 6 / 5);
  const PersonCut cut = CutPerson(p.image, box);
  ASSERT_TRUE(cut.problem.empty()) << cut.problem;
  // Measured 0.93; GrabCut's colour models leave some of the thin arms.
  EXPECT_GT(Iou(cut.mask, p.truth), 0.88);
  EXPECT_GE(cut.iterations, 2);
  EXPECT_GT(cut.box_share, 0.1);
  EXPECT_LT(cut.box_share, 0.9);
}

TEST(PhotoPerson, ImplausibleCutsAreRefusedWithAReason) {
  const Photo p = Waving();
  // A box on the sky alone: nothing to tell apart.
  const PersonCut sky = CutPerson(p.image, cv::Rect(5, 5, 60, 40));
  EXPECT_TRUE(sky.mask.empty());
  EXPECT_FALSE(sky.problem.empty());
  // A flat photo.
  const cv::Mat flat(200, 200, CV_8UC3, cv::Scalar(120, 120, 120));
  const PersonCut none = CutPerson(flat, cv::Rect(50, 20, 80, 160));
  EXPECT_TRUE(none.mask.empty());
  EXPECT_FALSE(none.problem.empty());
  // Off the photo.
  EXPECT_FALSE(CutPerson(flat, cv::Rect(300, 300, 50, 50)).problem.empty());
}

TEST(PhotoPerson, DetectorsFindTheFigureAndNobodyInAnEmptyPhoto) {
  const Photo p = Waving();
  const std::vector<PersonDetection> people = DetectPeople(p.image);
  ASSERT_FALSE(people.empty());
  const cv::Rect t = cv::boundingRect(p.truth);
  const cv::Rect& b = people[0].box;
  EXPECT_GT(static_cast<double>((b & t).area()) / (b | t).area(), 0.4) << people[0].detector;
  const cv::Mat flat(300, 300, CV_8UC3, cv::Scalar(90, 120, 150));
  EXPECT_TRUE(DetectPeople(flat).empty());
}

TEST(PhotoPerson, AMissingCascadeIsBadInput) {
  DetectOptions o;
  o.detectors = {"face"};
  o.cascades = "/nonexistent";
  const cv::Mat flat(100, 100, CV_8UC3, cv::Scalar(90, 120, 150));
  EXPECT_THROW(DetectPeople(flat, o), InputError);
}

}  // namespace
}  // namespace cmotion
