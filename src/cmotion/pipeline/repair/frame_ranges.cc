#include "cmotion/pipeline/repair/frame_ranges.h"

#include <algorithm>
#include <regex>

#include "cmotion/core/error.h"

namespace cmotion {

std::vector<FrameSpan> ParseFrameRanges(const std::string& flag, const std::string& text,
                                        int frames) {
  static const std::regex kRange(R"(\s*(\d{1,9})\s*(?:-\s*(\d{1,9}))?\s*)");
  if (text.empty()) throw InputError(flag, "is empty");
  std::vector<FrameSpan> spans;
  std::size_t at = 0;
  while (at <= text.size()) {
    const std::size_t comma = std::min(text.find(',', at), text.size());
    const std::string part = text.substr(at, comma - at);
    std::smatch m;
    if (!std::regex_match(part, m, kRange)) {
      throw InputError(
          flag, "expected A-B[,C-D...] (inclusive, 0-based frame numbers), got '" + part + "'");
    }
    FrameSpan s;
    s.first = std::stoi(m[1]);
    s.last = m[2].matched ? std::stoi(m[2]) : s.first;
    if (s.last < s.first) throw InputError(flag, "range " + part + " is reversed");
    if (s.last >= frames) {
      throw InputError(flag, "range " + part + " lies outside the clip's frames 0-" +
                                 std::to_string(frames - 1));
    }
    spans.push_back(s);
    at = comma + 1;
  }
  std::sort(spans.begin(), spans.end(),
            [](const FrameSpan& a, const FrameSpan& b) { return a.first < b.first; });
  std::vector<FrameSpan> joined;
  for (const FrameSpan& s : spans) {
    if (!joined.empty() && s.first <= joined.back().last) {
      throw InputError(flag, "ranges " + std::to_string(joined.back().first) + "-" +
                                 std::to_string(joined.back().last) + " and " +
                                 std::to_string(s.first) + "-" + std::to_string(s.last) +
                                 " overlap");
    }
    if (!joined.empty() && s.first == joined.back().last + 1)
      joined.back().last = s.last;
    else
      joined.push_back(s);
  }
  return joined;
}

std::vector<FrameSpan> ParseMissing(const std::string& text, int frames) {
  std::vector<FrameSpan> joined = ParseFrameRanges("--missing", text, frames);
  if (joined.size() == 1 && joined[0].first == 0 && joined[0].last == frames - 1) {
    throw InputError("--missing",
                     "covers every frame of the clip: no good frame is left to repair from");
  }
  return joined;
}

}  // namespace cmotion
