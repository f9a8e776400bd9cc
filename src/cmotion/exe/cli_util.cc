#include "cmotion/exe/cli_util.h"

#include <iostream>
#include <regex>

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
    throw InputError(app.get_name(), e.what());
  }
  return false;
}

}  // namespace cmotion
