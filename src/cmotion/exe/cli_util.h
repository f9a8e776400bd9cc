// Shared pieces of the subcommands' flag parsing.
#pragma once

#include <string>

#include <CLI/CLI.hpp>
#include <opencv2/core.hpp>

namespace cmotion {

/// Parses "WxH" (e.g. "360x300"); throws InputError naming `flag`.
cv::Size ParseSize(const std::string& text, const std::string& flag);

/// Runs `app.parse`; on --help prints it and returns 0 through `exit_code`
/// (returning true); a parse error becomes an InputError naming the flag.
bool ParseOrExit(CLI::App& app, int argc, char** argv, int* exit_code);

}  // namespace cmotion
