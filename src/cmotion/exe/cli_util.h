// Shared pieces of the subcommands' flag parsing.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <opencv2/core.hpp>

namespace cmotion {

/// --force's help: what it lets a run replace, and what it never does.
inline constexpr const char* kForceHelp =
    "replace an existing output that cmotion did not write (a folder holding other files, a "
    "picture or video without cmotion's mark); an output that is one of the inputs is refused "
    "even so";

/// Parses "WxH" (e.g. "360x300"); throws InputError naming `flag`.
cv::Size ParseSize(const std::string& text, const std::string& flag);

/// Parses "X,Y" (non-negative pixels); throws InputError naming `flag`.
cv::Point ParsePoint(const std::string& text, const std::string& flag);

/// Runs `app.parse`; on --help prints it and returns 0 through `exit_code`
/// (returning true); a parse error becomes an InputError naming the flag.
bool ParseOrExit(CLI::App& app, int argc, char** argv, int* exit_code);

/// One entry of a picture's legend: a short line of `colour` and its text.
struct LegendEntry {
  cv::Scalar colour;
  std::string text;
};

/// Draws `entries` in rows from `top_left` on `canvas` (CV_8UC3), wrapping
/// at its width; returns the height used, pixels. With `canvas` empty, only
/// measures (for a canvas `width` wide).
int DrawLegend(cv::Mat* canvas, int width, cv::Point top_left,
               const std::vector<LegendEntry>& entries);

}  // namespace cmotion
