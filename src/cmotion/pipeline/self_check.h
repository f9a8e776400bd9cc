// The self-check of a run: each output frame's silhouette measured beside
// the reference frame it follows, and the frames where ours changes in a
// way the reference does not (the person's area jumping, falling apart,
// holes, feet leaving the ground, reaching the picture's edge).
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace cmotion {

/// One silhouette's figures. Components and holes count only pieces of at
/// least half a percent of the area (0.2 % for holes, and 12 pixels), so
/// that the specks of an anti-aliased edge are not counted.
struct SilhouetteFigures {
  int area = 0;
  int components = 0;         // pieces of foreground (8-connected)
  int holes = 0;              // pieces of background enclosed by it (4-connected)
  int top = -1, bottom = -1;  // first and last rows it covers; -1 when empty
  bool at_border = false;     // it reaches the image's edge
  int Height() const { return bottom < 0 ? 0 : bottom - top + 1; }
};

/// `mask`: CV_8UC1, non-zero on the person.
SilhouetteFigures MeasureSilhouette(const cv::Mat& mask);

/// The pieces of `binary` (non-zero) of at least `least` pixels, those
/// touching its edge left out when `skip_touching_edge`.
int CountPieces(const cv::Mat& binary, int connectivity, int least, bool skip_touching_edge);
/// The least area of a counted foreground piece of a silhouette of `area`.
inline int LeastPiece(int area) { return area / 200 > 12 ? area / 200 : 12; }

/// An output frame and the reference frame it follows.
struct FrameCheck {
  SilhouetteFigures ours, reference;
};

struct SelfCheckLimits {
  /// A frame-to-frame area change over `area_change` is flagged when the
  /// reference's change at that step is `area_slack` less or more.
  double area_change = 0.15;
  double area_slack = 0.05;
  /// Feet (the lowest row) farther than this share of the person's height
  /// from frame 0's, where the reference's are within it of its own.
  double ground = 0.05;
};

struct SelfCheckFinding {
  int frame = 0;
  /// "area", "components", "holes", "ground" or "border".
  std::string what;
  double ours = 0, reference = 0;  // the figures compared
};

/// `frames[0]` is the photo itself. A frame is flagged for: its area
/// changing from the last frame's by more than the limits let the
/// reference's; more components or more holes than the reference frame
/// has (and than frame 0, for components); its lowest row off frame 0's
/// ground line where the reference's is on its own; reaching the border
/// when frame 0 does not.
std::vector<SelfCheckFinding> FindProblems(const std::vector<FrameCheck>& frames,
                                           const SelfCheckLimits& limits = {});

/// One line for a warning: how many frames were flagged and for what, the
/// first frames of each, e.g. "area jumps at 3, 7; holes at 12-15".
std::string SummarizeProblems(const std::vector<SelfCheckFinding>& findings, int frames);

}  // namespace cmotion
