// Frame ranges as the flags name them ("A-B[,C-D...]").
#pragma once

#include <string>
#include <vector>

namespace cmotion {

/// Frames first..last of a clip, inclusive, 0-based.
struct FrameSpan {
  int first = 0;
  int last = 0;
  int length() const { return last - first + 1; }
  bool operator==(const FrameSpan& o) const { return first == o.first && last == o.last; }
};

/// Parses "A-B[,C-D...]" ("A" alone: one frame) for a clip of `frames`
/// frames: sorted, touching ranges joined. Throws InputError("--missing")
/// when it is malformed, a range is reversed, ranges overlap, a frame lies
/// outside 0..frames-1, or every frame would be missing.
std::vector<FrameSpan> ParseMissing(const std::string& text, int frames);

/// ParseMissing's reading of "A-B[,C-D...]" for any flag (`flag` names it
/// in the errors), without the every-frame rule.
std::vector<FrameSpan> ParseFrameRanges(const std::string& flag, const std::string& text,
                                        int frames);

}  // namespace cmotion
