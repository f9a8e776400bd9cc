// Keywords parsed by a command's own flag declarations (CLI11), so that the
// module's options have the command line's defaults, checks and messages:
// name=value as --name value, True as --name, False left out, a list or
// tuple as --name a,b.
#pragma once

#include <set>
#include <string>
#include <vector>

#include <pybind11/pybind11.h>
#include <CLI/CLI.hpp>

namespace cmotion::py_module {

namespace py = pybind11;

/// The command-line words of `given`'s keywords but those in `skip`.
std::vector<std::string> FlagWords(const py::dict& given, const std::set<std::string>& skip);

/// Parses `words` with `app` as the command line does (ParseOrExit):
/// an InputError names the flag at fault, or the unknown one.
void ParseFlagWords(CLI::App& app, const std::vector<std::string>& words);

}  // namespace cmotion::py_module
