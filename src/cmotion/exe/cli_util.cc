#include "cmotion/exe/cli_util.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <regex>
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "cmotion/core/error.h"

namespace cmotion {

cv::Size ParseSize(const std::string& text, const std::string& flag) {
  static const std::regex kSize(R"((\d{1,5})[xX](\d{1,5}))");
  std::smatch m;
  if (!std::regex_match(text, m, kSize)) {
    throw InputError(flag, "expected WIDTHxHEIGHT, got '" + text + "'");
  }
  const cv::Size size(std::stoi(m[1].str()), std::stoi(m[2].str()));
  if (size.width < 16 || size.height < 16 || size.width > 8192 || size.height > 8192) {
    throw InputError(flag, "size must be between 16 and 8192 on each side");
  }
  return size;
}

namespace {

int EditDistance(const std::string& a, const std::string& b) {
  std::vector<int> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = static_cast<int>(j);
  for (std::size_t i = 1; i <= a.size(); ++i) {
    int diagonal = row[0];
    row[0] = static_cast<int>(i);
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const int up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1] ? 1 : 0)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

// " (did you mean --x?)" for the app's long flag nearest `name`, if near.
std::string Suggestion(const CLI::App& app, const std::string& name) {
  std::string best;
  int best_distance = 3;
  for (const CLI::Option* option : app.get_options()) {
    for (const std::string& long_name : option->get_lnames()) {
      const int d = EditDistance(name, "--" + long_name);
      if (d < best_distance) best_distance = d, best = "--" + long_name;
    }
  }
  return best.empty() ? "" : " (did you mean " + best + "?)";
}

// Whether CLI11's type name ("FLOAT", "INT:INT in [0 - 256]", ...) is a
// number's.
bool IsNumberType(const std::string& type) {
  for (const char* number : {"FLOAT", "INT", "UINT", "NUMBER"}) {
    const std::size_t n = std::strlen(number);
    if (type.compare(0, n, number) == 0 && (type.size() == n || type[n] == ':')) return true;
  }
  return false;
}

bool IsNumber(const std::string& text) {
  if (text.empty()) return false;
  char* end = nullptr;
  std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size();
}

}  // namespace

cv::Point ParsePoint(const std::string& text, const std::string& flag) {
  static const std::regex kPoint(R"((\d{1,6}),(\d{1,6}))");
  std::smatch m;
  if (!std::regex_match(text, m, kPoint)) throw InputError(flag, "expected X,Y");
  return {std::stoi(m[1]), std::stoi(m[2])};
}

bool ParseOrExit(CLI::App& app, int argc, char** argv, int* exit_code) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    *exit_code = 0;
    return true;
  } catch (const CLI::CallForVersion&) {
    *exit_code = 0;
    return true;
  } catch (const CLI::ParseError& e) {
    // A misspelt flag is named first: CLI11 checks the required flags
    // before it looks at the ones it does not know.
    for (int i = 1; i < argc; ++i) {
      const std::string arg = argv[i];
      if (arg.size() < 2 || arg[0] != '-' || std::isdigit(static_cast<unsigned char>(arg[1])) ||
          arg == "--") {
        continue;
      }
      const std::string name = arg.substr(0, arg.find('='));
      if (app.get_option_no_throw(name) != nullptr) continue;
      throw InputError(
          name, "unknown flag" + Suggestion(app, name) + " (see " + app.get_name() + " --help)");
    }
    // A word given to a number flag: CLI11's range check says "not in range".
    for (const CLI::Option* option : app.get_options()) {
      if (!IsNumberType(option->get_type_name())) continue;
      for (const std::string& value : option->results()) {
        if (!IsNumber(value)) {
          throw InputError(option->get_name(), "'" + value + "' is not a number");
        }
      }
    }
    // CLI11's message names the flag first ("--x: ..."): it becomes the
    // subject, so that the command is not named twice.
    const std::string what = e.what();
    const std::size_t colon = what.find(": ");
    if (what.rfind("--", 0) == 0 && colon != std::string::npos) {
      throw InputError(what.substr(0, colon), what.substr(colon + 2));
    }
    const std::size_t space = what.find(' ');
    if (what.rfind("--", 0) == 0 && space != std::string::npos) {
      throw InputError(what.substr(0, space), what.substr(space + 1));  // "--x is required"
    }
    throw InputError("command line", what);
  }
  return false;
}

int DrawLegend(cv::Mat* canvas, int width, cv::Point top_left,
               const std::vector<LegendEntry>& entries) {
  constexpr double kFont = 0.45;
  constexpr int kRow = 18, kSwatch = 22, kGap = 16;
  int x = top_left.x, y = top_left.y;
  for (const LegendEntry& e : entries) {
    int base = 0;
    const cv::Size text = cv::getTextSize(e.text, cv::FONT_HERSHEY_SIMPLEX, kFont, 1, &base);
    const int w = kSwatch + 6 + text.width;
    if (x > top_left.x && x + w > width - top_left.x) {
      x = top_left.x;
      y += kRow;
    }
    if (canvas != nullptr && !canvas->empty()) {
      cv::line(*canvas, {x, y + kRow / 2}, {x + kSwatch, y + kRow / 2}, e.colour, 3, cv::LINE_AA);
      cv::putText(*canvas, e.text, {x + kSwatch + 6, y + kRow / 2 + text.height / 2},
                  cv::FONT_HERSHEY_SIMPLEX, kFont, cv::Scalar(40, 40, 40), 1, cv::LINE_AA);
    }
    x += w + kGap;
  }
  return y + kRow - top_left.y;
}

}  // namespace cmotion
