#include "cmotion/segment/tracks.h"

#include <algorithm>
#include <cmath>
#include <deque>

#include <opencv2/imgproc.hpp>

#include "cmotion/core/check.h"
#include "cmotion/core/error.h"
#include "cmotion/core/median.h"

namespace cmotion {
namespace {

struct Component {
  cv::Rect box;
  cv::Point2d centre;
  int area = 0;
  int label = 0;
};

// What the linker knows of a live track beyond its frames.
struct Live {
  PersonTrack track;
  cv::Rect box;        // the last box its motion was updated from
  cv::Point2d centre;  // and centroid
  cv::Point2d velocity{0, 0};
  int moved_at = 0;          // the frame of box and centre
  int seen_at = 0;           // the last frame it was seen in, merged or not
  std::deque<double> areas;  // recent clean areas
  int odd_areas = 0;         // consecutive frames of area jump
  bool ended = false;
};

double Intersection(const cv::Rect& a, const cv::Rect& b) { return (a & b).area(); }

// The component's mask in `box` (which holds it), holes filled.
cv::Mat ComponentMask(const cv::Mat& labels, const std::vector<int>& members, const cv::Rect& box) {
  cv::Mat mask = cv::Mat::zeros(box.size(), CV_8UC1);
  for (int y = 0; y < box.height; ++y) {
    const int* l = labels.ptr<int>(box.y + y) + box.x;
    uchar* m = mask.ptr<uchar>(y);
    for (int x = 0; x < box.width; ++x) {
      for (int c : members) {
        if (l[x] == c) m[x] = 255;
      }
    }
  }
  std::vector<std::vector<cv::Point>> outer;
  cv::findContours(mask.clone(), outer, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
  cv::drawContours(mask, outer, -1, cv::Scalar(255), cv::FILLED);
  return mask;
}

cv::Point2d Predicted(const Live& l, int t) {
  return l.centre + l.velocity * static_cast<double>(t - l.moved_at);
}

cv::Rect PredictedBox(const Live& l, int t) {
  const cv::Point2d shift = l.velocity * static_cast<double>(t - l.moved_at);
  return l.box +
         cv::Point(static_cast<int>(std::lround(shift.x)), static_cast<int>(std::lround(shift.y)));
}

// Several components taken as one person: their labels, box, area and
// area-weighted centroid.
struct Union {
  std::vector<int> labels;
  cv::Rect box;
  double area = 0;
  cv::Point2d centre{0, 0};
  void Add(const Component& c) {
    labels.push_back(c.label);
    box = labels.size() == 1 ? c.box : (box | c.box);
    const double total = area + c.area;
    centre = (centre * area + c.centre * static_cast<double>(c.area)) * (1.0 / total);
    area = total;
  }
};

bool AtBorder(const cv::Rect& box, const cv::Size& frame, int border) {
  return box.x <= border || box.y <= border || box.br().x >= frame.width - border ||
         box.br().y >= frame.height - border;
}

double RecentArea(const Live& l) {
  if (l.areas.empty()) return 0;
  return Median(std::vector<double>(l.areas.begin(), l.areas.end()));
}

// The foreground's components of at least `min_area` pixels; their labels
// in *labels.
std::vector<Component> FindComponents(const cv::Mat& fg, int min_area, cv::Mat* labels) {
  cv::Mat stats, centroids;
  const int count = cv::connectedComponentsWithStats(fg > 127, *labels, stats, centroids, 8);
  std::vector<Component> comps;
  for (int c = 1; c < count; ++c) {
    const int area = stats.at<int>(c, cv::CC_STAT_AREA);
    if (area < min_area) continue;
    comps.push_back(
        {cv::Rect(stats.at<int>(c, cv::CC_STAT_LEFT), stats.at<int>(c, cv::CC_STAT_TOP),
                  stats.at<int>(c, cv::CC_STAT_WIDTH), stats.at<int>(c, cv::CC_STAT_HEIGHT)),
         cv::Point2d(centroids.at<double>(c, 0), centroids.at<double>(c, 1)), area, c});
  }
  return comps;
}

// Candidate links of active track a and component c: score > 0 where the
// predicted box overlaps the component's, or the predicted centroid lies
// near it; cover, the share of the predicted box the component covers.
struct LinkScores {
  std::vector<std::vector<double>> score, cover;
};
LinkScores ScoreLinks(const std::vector<Live>& live, const std::vector<int>& active,
                      const std::vector<Component>& comps, int t, const TrackAllOptions& options) {
  const int nc = static_cast<int>(comps.size()), na = static_cast<int>(active.size());
  LinkScores s{std::vector<std::vector<double>>(na, std::vector<double>(nc, 0)),
               std::vector<std::vector<double>>(na, std::vector<double>(nc, 0))};
  for (int a = 0; a < na; ++a) {
    const Live& l = live[active[a]];
    const cv::Rect pb = PredictedBox(l, t);
    const cv::Point2d pc = Predicted(l, t);
    const double reach = options.max_jump * std::min(3, std::max(1, t - l.moved_at));
    for (int c = 0; c < nc; ++c) {
      const double inter = Intersection(pb, comps[c].box);
      const double overlap = inter / std::max(1, std::min(pb.area(), comps[c].box.area()));
      const double dist = cv::norm(pc - comps[c].centre);
      s.cover[a][c] = inter / std::max(1, pb.area());
      if (overlap > 0.3 || dist < reach) s.score[a][c] = overlap + 1.0 / (1.0 + dist / 10.0);
    }
  }
  return s;
}

// Which component each active track took and how.
struct Links {
  std::vector<int> comp_owner;              // the track a component went to alone
  std::vector<std::vector<int>> merged_on;  // the tracks sharing a merged component
  std::vector<int> track_comp;              // each track's component (-1: unseen)
  std::vector<std::vector<int>> extra;      // each track's split-off pieces
  bool Free(int c) const { return comp_owner[c] < 0 && merged_on[c].empty(); }
  bool Merged(int c) const { return !merged_on[c].empty(); }
};

// Merges: a component over most of the predicted boxes of two or more
// tracks (side by side, or one in front of the other).
void FindMerges(const LinkScores& s, const std::vector<Live>& live, const std::vector<int>& active,
                const std::vector<Component>& comps, Links* links) {
  for (int c = 0; c < static_cast<int>(comps.size()); ++c) {
    std::vector<int> on;
    for (int a = 0; a < static_cast<int>(active.size()); ++a) {
      // A fragment's track (a hand, a foot) is not a person merging.
      const bool whole = RecentArea(live[active[a]]) >= 0.2 * comps[c].area;
      if (s.score[a][c] > 0 && s.cover[a][c] > 0.5 && whole) on.push_back(a);
    }
    if (on.size() < 2) continue;
    links->merged_on[c] = on;
    for (int a : on) links->track_comp[a] = c;
  }
}

// One to one, best links first.
void LinkOneToOne(const LinkScores& s, Links* links) {
  struct Link {
    double s;
    int a, c;
  };
  std::vector<Link> order;
  const int na = static_cast<int>(s.score.size());
  for (int a = 0; a < na; ++a) {
    for (int c = 0; c < static_cast<int>(s.score[a].size()); ++c) {
      if (s.score[a][c] > 0) order.push_back({s.score[a][c], a, c});
    }
  }
  std::sort(order.begin(), order.end(), [](const Link& x, const Link& y) {
    return x.s != y.s ? x.s > y.s : (x.a != y.a ? x.a < y.a : x.c < y.c);
  });
  for (const Link& link : order) {
    if (links->track_comp[link.a] >= 0 || links->comp_owner[link.c] >= 0 || links->Merged(link.c))
      continue;
    links->track_comp[link.a] = link.c;
    links->comp_owner[link.c] = link.a;
  }
}

// Splits: a left-over component inside a linked track's predicted box
// (grown by a fifth across and a tenth up and down: an occluder cuts the
// person in two).
void FindSplits(const LinkScores& s, const std::vector<Live>& live, const std::vector<int>& active,
                const std::vector<Component>& comps, int t, Links* links) {
  for (int c = 0; c < static_cast<int>(comps.size()); ++c) {
    if (!links->Free(c)) continue;
    int best = -1;
    double best_score = 0;
    for (int a = 0; a < static_cast<int>(active.size()); ++a) {
      const int own = links->track_comp[a];
      if (own < 0 || links->Merged(own) || s.score[a][c] <= 0) continue;
      const cv::Rect pb = PredictedBox(live[active[a]], t);
      const cv::Rect grown(pb.x - pb.width / 5, pb.y - pb.height / 10, pb.width * 7 / 5,
                           pb.height * 6 / 5);
      const double inside = Intersection(grown, comps[c].box) / comps[c].box.area();
      if (inside >= 0.7 && s.score[a][c] > best_score) best_score = s.score[a][c], best = a;
    }
    if (best >= 0) {
      links->extra[best].push_back(c);
      links->comp_owner[c] = best;
    }
  }
}

// A single (non-merged) sighting of a track: why it is not clean (empty:
// clean), from the first rule that holds.
std::string SightingFlaw(const Live& l, const Union& person, bool split, int t, cv::Size frame,
                         const TrackAllOptions& options, bool* odd_area) {
  const cv::Rect& box = person.box;
  const double recent = RecentArea(l);
  const double jump = cv::norm(person.centre - Predicted(l, t));
  *odd_area = l.areas.size() >= 3 && (person.area > options.area_jump * recent ||
                                      person.area * options.area_jump < recent);
  if (split) return "split";
  if (box.width > options.group_aspect * box.height) return "group";
  if (AtBorder(box, frame, options.border)) return "border";
  if (jump > options.max_jump) return "position jump";
  if (*odd_area) return "area jump";
  return "";
}

// The motion follows every single sighting; the recent areas only the
// clean ones (or a new size that has lasted).
void FollowSighting(const Union& person, bool clean, bool odd_area, int t,
                    const TrackAllOptions& options, Live* l) {
  const int dt = std::max(1, t - l->moved_at);
  const cv::Point2d v = (person.centre - l->centre) * (1.0 / dt);
  l->velocity = l->track.frames.empty() ? cv::Point2d(0, 0) : 0.5 * l->velocity + 0.5 * v;
  l->centre = person.centre;
  l->box = person.box;
  l->moved_at = t;
  l->odd_areas = odd_area ? l->odd_areas + 1 : 0;
  if (clean || l->odd_areas > 2 * options.max_missed) {
    l->areas.push_back(person.area);
    if (l->areas.size() > 5) l->areas.pop_front();
    if (!clean) l->odd_areas = 0;
  }
}

// Active track a's frame t: unseen, merged, or its component with the
// pieces split off it.
void RecordFrame(int a, const Links& links, const std::vector<Component>& comps,
                 const cv::Mat& labels, int t, cv::Size frame, const TrackAllOptions& options,
                 Live* l) {
  const int c = links.track_comp[a];
  TrackFrame f;
  if (c < 0) {
    f.flaw = "unseen";
    l->track.frames.push_back(f);
    if (t - l->seen_at > options.max_missed) l->ended = true;
    return;
  }
  l->seen_at = t;
  if (links.Merged(c)) {
    f.box = comps[c].box;
    f.mask = ComponentMask(labels, {comps[c].label}, f.box);
    f.flaw = "merged";
    l->track.frames.push_back(f);
    return;
  }
  Union person;
  person.Add(comps[c]);
  for (int e : links.extra[a]) person.Add(comps[e]);
  f.box = person.box;
  f.mask = ComponentMask(labels, person.labels, person.box);
  bool odd_area = false;
  f.flaw = SightingFlaw(*l, person, !links.extra[a].empty(), t, frame, options, &odd_area);
  FollowSighting(person, f.clean(), odd_area, t, options, l);
  l->track.frames.push_back(f);
}

// The left-over components in groups: pieces one above the other (their
// columns overlapping, the gap between them small) are one person cut by
// the foreground's holes. Each component's group root.
std::vector<int> GroupLeftOvers(const std::vector<Component>& comps, const Links& links) {
  const int nc = static_cast<int>(comps.size());
  std::vector<int> group(nc);
  for (int c = 0; c < nc; ++c) group[c] = c;
  const auto root = [&group](int c) {
    while (group[c] != c) c = group[c] = group[group[c]];
    return c;
  };
  for (int c = 0; c < nc; ++c) {
    for (int d = c + 1; d < nc; ++d) {
      if (!links.Free(c) || !links.Free(d)) continue;
      const cv::Rect& p = comps[c].box;
      const cv::Rect& q = comps[d].box;
      const int cols = std::min(p.br().x, q.br().x) - std::max(p.x, q.x);
      const int gap = std::max(p.y, q.y) - std::min(p.br().y, q.br().y);
      if (cols > 0.5 * std::min(p.width, q.width) && gap < 0.25 * std::max(p.height, q.height))
        group[root(d)] = root(c);
    }
  }
  for (int c = 0; c < nc; ++c) group[c] = root(c);
  return group;
}

// A new track from one group of left-over components, first seen at t.
Live StartTrack(const Union& person, const cv::Mat& labels, int id, int t, cv::Size frame,
                const TrackAllOptions& options) {
  Live l;
  l.track.id = id;
  l.track.first = t;
  l.box = person.box;
  l.centre = person.centre;
  l.moved_at = l.seen_at = t;
  TrackFrame f;
  f.box = person.box;
  f.mask = ComponentMask(labels, person.labels, f.box);
  if (AtBorder(f.box, frame, options.border))
    f.flaw = "border";
  else if (f.box.width > options.group_aspect * f.box.height)
    f.flaw = "group";
  l.areas.push_back(person.area);
  l.track.frames.push_back(f);
  return l;
}

}  // namespace

void TrackAllOptions::Check() const {
  CMOTION_CHECK(min_area >= 1 && min_frames >= 1 && max_jump > 0 && area_jump > 1 && border >= 0 &&
                max_missed >= 0)
      << "TrackAllOptions";
}

int PersonTrack::clean_frames() const {
  return static_cast<int>(
      std::count_if(frames.begin(), frames.end(), [](const TrackFrame& f) { return f.clean(); }));
}

std::pair<int, int> PersonTrack::LongestCleanRun(int from, int to) const {
  std::pair<int, int> best{-1, -2};
  int run_start = -1;
  const int lo = std::max(from, first), hi = std::min(to, last());
  for (int i = lo; i <= hi + 1; ++i) {
    const bool ok = i <= hi && at(i).clean();
    if (ok && run_start < 0) run_start = i;
    if (!ok && run_start >= 0) {
      if (i - run_start > best.second - best.first + 1) best = {run_start, i - 1};
      run_start = -1;
    }
  }
  return best;
}

cv::Rect PersonTrack::Box() const {
  cv::Rect box;
  for (const TrackFrame& f : frames) {
    if (f.mask.empty()) continue;
    box = box.area() == 0 ? f.box : (box | f.box);
  }
  return box;
}

cv::Mat PersonTrack::FullMask(int index, cv::Size size) const {
  cv::Mat full = cv::Mat::zeros(size, CV_8UC1);
  const TrackFrame& f = at(index);
  if (!f.mask.empty()) f.mask.copyTo(full(f.box));
  return full;
}

struct PersonTracker::Impl {
  TrackAllOptions options;
  std::vector<Live> live;
  int next_id = 0;
  int t = 0;
  cv::Size size;
};

PersonTracker::PersonTracker(const TrackAllOptions& options, int first_index)
    : impl_(std::make_unique<Impl>()) {
  options.Check();
  impl_->options = options;
  impl_->t = first_index;
}

PersonTracker::~PersonTracker() = default;

void PersonTracker::Add(const cv::Mat& fg) {
  const TrackAllOptions& options = impl_->options;
  std::vector<Live>& live = impl_->live;
  if (impl_->size.area() == 0) impl_->size = fg.size();
  CMOTION_CHECK(fg.type() == CV_8UC1 && fg.size() == impl_->size);
  const int t = impl_->t++;
  cv::Mat labels;
  const std::vector<Component> comps = FindComponents(fg, options.min_area, &labels);
  std::vector<int> active;
  for (std::size_t i = 0; i < live.size(); ++i) {
    if (!live[i].ended) active.push_back(static_cast<int>(i));
  }
  const int nc = static_cast<int>(comps.size()), na = static_cast<int>(active.size());
  // Link the live tracks to the components: merges, one to one, splits.
  const LinkScores scores = ScoreLinks(live, active, comps, t, options);
  Links links{std::vector<int>(nc, -1), std::vector<std::vector<int>>(nc), std::vector<int>(na, -1),
              std::vector<std::vector<int>>(na)};
  FindMerges(scores, live, active, comps, &links);
  LinkOneToOne(scores, &links);
  FindSplits(scores, live, active, comps, t, &links);
  for (int a = 0; a < na; ++a) {
    RecordFrame(a, links, comps, labels, t, fg.size(), options, &live[active[a]]);
  }
  // Left-over components start tracks, a group of pieces one track.
  const std::vector<int> group = GroupLeftOvers(comps, links);
  for (int c = 0; c < nc; ++c) {
    if (!links.Free(c) || group[c] != c) continue;
    Union person;
    for (int d = 0; d < nc; ++d) {
      if (links.Free(d) && group[d] == c) person.Add(comps[d]);
    }
    live.push_back(StartTrack(person, labels, impl_->next_id++, t, fg.size(), options));
  }
}

std::vector<PersonTrack> PersonTracker::Finish() {
  const TrackAllOptions& options = impl_->options;
  std::vector<PersonTrack> out;
  std::vector<Live>& live = impl_->live;
  for (Live& l : live) {
    std::vector<TrackFrame>& f = l.track.frames;
    while (!f.empty() && f.back().mask.empty()) f.pop_back();
    const int seen = static_cast<int>(
        std::count_if(f.begin(), f.end(), [](const TrackFrame& x) { return !x.mask.empty(); }));
    if (seen < options.min_frames) continue;
    out.push_back(std::move(l.track));
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const PersonTrack& a, const PersonTrack& b) { return a.first < b.first; });
  for (std::size_t i = 0; i < out.size(); ++i) out[i].id = static_cast<int>(i);
  live.clear();
  return out;
}

std::vector<PersonTrack> TrackAll(const std::vector<cv::Mat>& foreground,
                                  const TrackAllOptions& options, int first_index) {
  PersonTracker tracker(options, first_index);
  for (const cv::Mat& fg : foreground) tracker.Add(fg);
  return tracker.Finish();
}

const PersonTrack& ChooseTrack(const std::vector<PersonTrack>& tracks, int from, int to, int id,
                               cv::Point seed, std::string* why) {
  const std::string range = std::to_string(from) + "-" + std::to_string(to);
  if (id >= 0) {
    for (const PersonTrack& t : tracks) {
      if (t.id != id) continue;
      if (t.last() < from || t.first > to) {
        throw InputError("--track-id",
                         "track " + std::to_string(id) + " (frames " + std::to_string(t.first) +
                             "-" + std::to_string(t.last()) + ") is not in frames " + range);
      }
      *why = "--track-id " + std::to_string(id);
      return t;
    }
    throw InputError("--track-id", "no track " + std::to_string(id) + " (the video has " +
                                       std::to_string(tracks.size()) + " tracks, 0-based)");
  }
  if (seed.x >= 0 && seed.y >= 0) {
    const PersonTrack* best = nullptr;
    double best_dist = 40;
    for (const PersonTrack& t : tracks) {
      if (from < t.first || from > t.last()) continue;
      const TrackFrame& f = t.at(from);
      if (f.mask.empty()) continue;
      double dist = 1e9;
      if (f.box.contains(seed) && f.mask.at<uchar>(seed - f.box.tl())) {
        dist = 0;
      } else {
        const double dx = std::max({f.box.x - seed.x, 0, seed.x - (f.box.br().x - 1)});
        const double dy = std::max({f.box.y - seed.y, 0, seed.y - (f.box.br().y - 1)});
        dist = std::hypot(dx, dy) + 0.5;
      }
      if (dist < best_dist) {
        best_dist = dist;
        best = &t;
      }
    }
    if (best == nullptr) {
      throw InputError("--track", "no person at " + std::to_string(seed.x) + "," +
                                      std::to_string(seed.y) + " in frame " + std::to_string(from));
    }
    *why = "--track " + std::to_string(seed.x) + "," + std::to_string(seed.y) + ": track " +
           std::to_string(best->id) + (best_dist == 0 ? " holds it" : " is nearest");
    return *best;
  }
  const PersonTrack* best = nullptr;
  int best_len = 0;
  for (const PersonTrack& t : tracks) {
    const auto run = t.LongestCleanRun(from, to);
    const int len = run.second - run.first + 1;
    if (len > best_len) best_len = len, best = &t;
  }
  if (best == nullptr) {
    throw InputError("--reference", "no person is tracked cleanly in frames " + range + " (" +
                                        std::to_string(tracks.size()) + " tracks)");
  }
  *why =
      "the longest clean track in frames " + range + " (" + std::to_string(best_len) + " frames)";
  return *best;
}

}  // namespace cmotion
