// Keyword options of the Python module's functions, named as the command
// line's flags with underscores (points=200 for --points 200, no_carve=True
// for --no-carve): read one by one with the CLI's defaults, then Finish()
// refuses any left over, naming the nearest known one.
#pragma once

#include <set>
#include <string>

#include <pybind11/pybind11.h>

namespace cmotion::py_module {

namespace py = pybind11;

/// "--" + `name` with underscores as dashes: the flag named in errors.
std::string FlagOf(const std::string& name);

class Keywords {
 public:
  /// `given` the caller's keywords; `command` names the function in errors.
  Keywords(py::dict given, std::string command);

  /// The option `name` converted to T (InputError naming the flag when it
  /// cannot be), or `fallback` when it is not given or None.
  template <class T>
  T Get(const std::string& name, T fallback) {
    known_.insert(name);
    if (!given_.contains(name.c_str()) || given_[name.c_str()].is_none()) return fallback;
    return Convert<T>(given_[name.c_str()], name);
  }
  /// Whether `name` was given (and is not None).
  bool Has(const std::string& name);
  /// A flag given as True/False (default false).
  bool Flag(const std::string& name) { return Get<bool>(name, false); }
  /// The raw object (None when not given); marks it known.
  py::object Object(const std::string& name);
  /// Throws InputError for the first keyword no Get() asked for.
  void Finish() const;

 private:
  template <class T>
  T Convert(const py::handle& value, const std::string& name) const;

  py::dict given_;
  std::string command_;
  std::set<std::string> known_;
};

template <>
bool Keywords::Convert<bool>(const py::handle& value, const std::string& name) const;
template <>
int Keywords::Convert<int>(const py::handle& value, const std::string& name) const;
template <>
double Keywords::Convert<double>(const py::handle& value, const std::string& name) const;
template <>
std::string Keywords::Convert<std::string>(const py::handle& value, const std::string& name) const;

}  // namespace cmotion::py_module
