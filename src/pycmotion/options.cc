#include "options.h"

#include <algorithm>
#include <vector>

#include "cmotion/core/error.h"

namespace cmotion::py_module {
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

std::string TypeName(const py::handle& value) { return py::str(value.get_type().attr("__name__")); }

}  // namespace

std::string FlagOf(const std::string& name) {
  std::string flag = "--" + name;
  if (flag.back() == '_') flag.pop_back();  // from_ for --from
  std::replace(flag.begin(), flag.end(), '_', '-');
  return flag;
}

Keywords::Keywords(py::dict given, std::string command)
    : given_(std::move(given)), command_(std::move(command)) {}

bool Keywords::Has(const std::string& name) {
  known_.insert(name);
  return given_.contains(name.c_str()) && !given_[name.c_str()].is_none();
}

py::object Keywords::Object(const std::string& name) {
  known_.insert(name);
  if (!given_.contains(name.c_str())) return py::none();
  return given_[name.c_str()];
}

void Keywords::Finish() const {
  for (const auto& [key, value] : given_) {
    const std::string name = py::str(key);
    if (known_.count(name)) continue;
    std::string best;
    int best_distance = 3;
    for (const std::string& k : known_) {
      const int d = EditDistance(name, k);
      if (d < best_distance) best_distance = d, best = k;
    }
    throw InputError(name, "unknown option of " + command_ +
                               (best.empty() ? "" : " (did you mean " + best + "?)"));
  }
}

template <>
bool Keywords::Convert<bool>(const py::handle& value, const std::string& name) const {
  if (!py::isinstance<py::bool_>(value))
    throw InputError(FlagOf(name), "expected True or False, got " + TypeName(value));
  return value.cast<bool>();
}

template <>
int Keywords::Convert<int>(const py::handle& value, const std::string& name) const {
  if (py::isinstance<py::bool_>(value) || !py::isinstance<py::int_>(value))
    throw InputError(FlagOf(name), "expected an integer, got " + TypeName(value));
  const long long v = value.cast<long long>();
  if (v < -2147483647LL || v > 2147483647LL) throw InputError(FlagOf(name), "is out of range");
  return static_cast<int>(v);
}

template <>
double Keywords::Convert<double>(const py::handle& value, const std::string& name) const {
  if (py::isinstance<py::bool_>(value) ||
      !(py::isinstance<py::int_>(value) || py::isinstance<py::float_>(value)))
    throw InputError(FlagOf(name), "expected a number, got " + TypeName(value));
  return value.cast<double>();
}

template <>
std::string Keywords::Convert<std::string>(const py::handle& value, const std::string& name) const {
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  // A path-like object (pathlib.Path) as its text; a number as the CLI reads it.
  if (py::hasattr(value, "__fspath__")) return py::str(value.attr("__fspath__")());
  if (py::isinstance<py::int_>(value) && !py::isinstance<py::bool_>(value)) return py::str(value);
  throw InputError(FlagOf(name), "expected a string, got " + TypeName(value));
}

}  // namespace cmotion::py_module
