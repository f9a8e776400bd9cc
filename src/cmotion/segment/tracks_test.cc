#include "cmotion/segment/tracks.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "cmotion/core/error.h"

namespace cmotion {
namespace {

// Two people (ellipses, 20 x 50) walking towards each other along one row:
// they meet and overlap in the middle frames, then part. A third enters at
// the right border late.
struct Crossing {
  std::vector<cv::Mat> fg, a, b;
};

Crossing MakeCrossing(int frames) {
  Crossing c;
  for (int t = 0; t < frames; ++t) {
    cv::Mat a = cv::Mat::zeros(200, 320, CV_8UC1), b = a.clone();
    cv::ellipse(a, cv::Point(60 + 6 * t, 100), cv::Size(10, 25), 0, 0, 360, cv::Scalar(255), -1);
    cv::ellipse(b, cv::Point(260 - 6 * t, 100), cv::Size(10, 25), 0, 0, 360, cv::Scalar(255), -1);
    cv::Mat fg = a | b;
    if (t >= frames - 6) {
      cv::ellipse(fg, cv::Point(318, 40), cv::Size(10, 25), 0, 0, 360, cv::Scalar(255), -1);
    }
    c.fg.push_back(fg);
    c.a.push_back(a);
    c.b.push_back(b);
  }
  return c;
}

TEST(Tracks, TwoPeopleWhoCrossKeepTheirTracksAndTheMergeIsMarked) {
  const Crossing c = MakeCrossing(34);  // they touch from about frame 13 to 20
  TrackAllOptions o;
  o.min_frames = 5;
  const std::vector<PersonTrack> tracks = TrackAll(c.fg, o, 100);
  ASSERT_EQ(tracks.size(), 3u);
  // a starts on the left, b on the right; both from frame 100.
  const PersonTrack& a = tracks[0].Box().x < tracks[1].Box().x ? tracks[0] : tracks[1];
  const PersonTrack& b = &a == &tracks[0] ? tracks[1] : tracks[0];
  EXPECT_EQ(a.first, 100);
  EXPECT_EQ(a.last(), 133);
  EXPECT_EQ(b.last(), 133);
  int merged = 0;
  for (int t = 0; t < 34; ++t) {
    const bool touching = cv::countNonZero(c.a[t] & c.b[t]) > 0 ||
                          cv::countNonZero(c.fg[t]) < cv::countNonZero(c.a[t]) * 2;
    const TrackFrame& fa = a.at(100 + t);
    if (fa.flaw == "merged") ++merged;
    if (touching) {
      EXPECT_EQ(fa.flaw, "merged") << "frame " << t;
    } else if (t < 28) {
      // Apart: each track holds its own person, and only that person.
      EXPECT_TRUE(fa.clean()) << "frame " << t << ": " << fa.flaw;
      const cv::Mat full = a.FullMask(100 + t, c.fg[t].size());
      EXPECT_EQ(cv::countNonZero(full ^ c.a[t]), 0) << "frame " << t;
      const cv::Mat other = b.FullMask(100 + t, c.fg[t].size());
      EXPECT_EQ(cv::countNonZero(other ^ c.b[t]), 0) << "frame " << t;
    }
  }
  EXPECT_GE(merged, 3);
  // The third, cut by the right border, is never clean.
  const PersonTrack& edge = tracks[2];
  EXPECT_EQ(edge.first, 128);
  EXPECT_EQ(edge.clean_frames(), 0);
  EXPECT_EQ(edge.frames[0].flaw, "border");
  // The longest clean runs: the walkers' before they meet.
  const auto run = a.LongestCleanRun();
  EXPECT_EQ(run.first, 100);
  EXPECT_GE(run.second - run.first + 1, 10);
}

TEST(Tracks, AnOccluderThatCutsAPersonInTwoIsOneSplitPerson) {
  std::vector<cv::Mat> fg;
  for (int t = 0; t < 20; ++t) {
    cv::Mat m = cv::Mat::zeros(200, 320, CV_8UC1);
    cv::ellipse(m, cv::Point(60 + 8 * t, 100), cv::Size(12, 40), 0, 0, 360, cv::Scalar(255), -1);
    if (t >= 10 && t < 14) m.rowRange(95, 105).setTo(0);  // a rail in front of the middle
    fg.push_back(m);
  }
  TrackAllOptions o;
  o.min_frames = 5;
  const std::vector<PersonTrack> tracks = TrackAll(fg, o);
  ASSERT_EQ(tracks.size(), 1u);
  EXPECT_EQ(tracks[0].frames.size(), 20u);
  for (int t = 10; t < 14; ++t) EXPECT_EQ(tracks[0].at(t).flaw, "split") << t;
  EXPECT_TRUE(tracks[0].at(15).clean());
}

TEST(Tracks, AJumpInAreaAndAPersonUnseenAreMarked) {
  std::vector<cv::Mat> fg;
  for (int t = 0; t < 24; ++t) {
    cv::Mat m = cv::Mat::zeros(200, 320, CV_8UC1);
    const int rx = t == 12 ? 17 : 10;  // 1.7 times the area for one frame
    if (t != 16 && t != 17)            // gone for two frames
      cv::ellipse(m, cv::Point(60 + 5 * t, 100), cv::Size(rx, 25), 0, 0, 360, cv::Scalar(255), -1);
    fg.push_back(m);
  }
  TrackAllOptions o;
  o.min_frames = 5;
  const std::vector<PersonTrack> tracks = TrackAll(fg, o);
  ASSERT_EQ(tracks.size(), 1u);
  const PersonTrack& t = tracks[0];
  EXPECT_EQ(t.at(12).flaw, "area jump");
  EXPECT_EQ(t.at(16).flaw, "unseen");
  EXPECT_EQ(t.at(17).flaw, "unseen");
  EXPECT_TRUE(t.at(18).clean());
  EXPECT_TRUE(t.at(16).mask.empty());
  EXPECT_EQ(t.LongestCleanRun(), std::make_pair(0, 11));
  EXPECT_EQ(t.LongestCleanRun(13, 23), std::make_pair(18, 23));
}

TEST(Tracks, PeopleSideBySideAreAGroup) {
  std::vector<cv::Mat> fg;
  for (int t = 0; t < 10; ++t) {
    cv::Mat m = cv::Mat::zeros(200, 320, CV_8UC1);
    cv::rectangle(m, cv::Rect(60 + 5 * t, 80, 50, 50), cv::Scalar(255), -1);  // as wide as tall
    fg.push_back(m);
  }
  const std::vector<PersonTrack> tracks = TrackAll(fg, TrackAllOptions{});
  ASSERT_EQ(tracks.size(), 1u);
  EXPECT_EQ(tracks[0].clean_frames(), 0);
  EXPECT_EQ(tracks[0].at(3).flaw, "group");
}

TEST(Tracks, ChooseTrackByIdByPointOrTheLongestCleanRun) {
  const Crossing c = MakeCrossing(34);
  TrackAllOptions o;
  o.min_frames = 5;
  const std::vector<PersonTrack> tracks = TrackAll(c.fg, o);
  std::string why;
  EXPECT_EQ(ChooseTrack(tracks, 0, 33, 2, cv::Point(-1, -1), &why).id, 2);
  EXPECT_EQ(why, "--track-id 2");
  // A point on b in frame 0 (b is at x = 260 there).
  const PersonTrack& b = ChooseTrack(tracks, 0, 33, -1, cv::Point(260, 100), &why);
  EXPECT_NEAR(b.at(0).box.x + b.at(0).box.width / 2.0, 260, 2);
  EXPECT_NE(why.find("holds it"), std::string::npos);
  // Automatic: a walker (the edge track is never clean).
  const PersonTrack& best = ChooseTrack(tracks, 0, 33, -1, cv::Point(-1, -1), &why);
  EXPECT_LT(best.id, 2);
  EXPECT_NE(why.find("longest clean"), std::string::npos);
  EXPECT_THROW(ChooseTrack(tracks, 0, 33, 7, cv::Point(-1, -1), &why), InputError);
  EXPECT_THROW(ChooseTrack(tracks, 0, 33, -1, cv::Point(160, 190), &why), InputError);
  EXPECT_THROW(ChooseTrack({}, 0, 33, -1, cv::Point(-1, -1), &why), InputError);
}

}  // namespace
}  // namespace cmotion
