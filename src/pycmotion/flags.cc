#include "flags.h"

#include "cmotion/core/error.h"
#include "cmotion/exe/cli_util.h"
#include "options.h"

namespace cmotion::py_module {

std::vector<std::string> FlagWords(const py::dict& given, const std::set<std::string>& skip) {
  std::vector<std::string> words;
  for (const auto& [key, value] : given) {
    const std::string name = py::str(key);
    if (skip.count(name) || value.is_none()) continue;
    const std::string flag = FlagOf(name);
    if (py::isinstance<py::bool_>(value)) {
      if (value.cast<bool>()) words.push_back(flag);
      continue;
    }
    if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
      std::string joined;
      for (const py::handle item : value)
        joined += (joined.empty() ? "" : ",") + std::string(py::str(item));
      words.push_back(flag);
      words.push_back(joined);
      continue;
    }
    // str() of a float is its shortest round-trip form: the same double.
    words.push_back(flag);
    words.push_back(py::isinstance<py::str>(value) ? value.cast<std::string>()
                    : py::hasattr(value, "__fspath__")
                        ? std::string(py::str(value.attr("__fspath__")()))
                        : std::string(py::str(value)));
  }
  return words;
}

void ParseFlagWords(CLI::App& app, const std::vector<std::string>& words) {
  std::vector<std::string> args = {app.get_name()};
  args.insert(args.end(), words.begin(), words.end());
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  int exit_code = 0;
  if (ParseOrExit(app, static_cast<int>(argv.size()), argv.data(), &exit_code))
    throw InputError(app.get_name(), "help is cmotion's --help; see docs/python.md");
}

}  // namespace cmotion::py_module
