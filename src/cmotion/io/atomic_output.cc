#include "cmotion/io/atomic_output.h"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <regex>

#include "cmotion/core/error.h"

namespace cmotion {
namespace fs = std::filesystem;
namespace {

std::atomic<int> temp_counter{0};

// `out/` names the folder out: its trailing separators are dropped.
fs::path WithoutTrailingSeparators(fs::path p) {
  while (p.has_relative_path() && p.filename().empty()) p = p.parent_path();
  return p;
}

fs::path Absolute(const fs::path& p) {
  std::error_code ec;
  fs::path abs = fs::weakly_canonical(fs::absolute(p, ec), ec);
  return WithoutTrailingSeparators(ec ? fs::absolute(p) : abs);
}

bool IsWithin(const fs::path& inner, const fs::path& outer) {
  auto i = inner.begin();
  for (auto o = outer.begin(); o != outer.end(); ++o, ++i) {
    if (o->empty()) continue;  // trailing separator
    if (i == inner.end() || *i != *o) return false;
  }
  return true;
}

bool IsCmotionOutputName(const std::string& name) {
  static const std::regex kPattern(
      R"((frame|mask|overlay|mesh|corr|viz)_[^/]*\.png|[^/]*\.(json|png|gif|mp4|avi|txt))");
  return std::regex_match(name, kPattern);
}

fs::path ParentOf(const fs::path& target) {
  fs::path parent = Absolute(target).parent_path();
  return parent.empty() ? fs::path(".") : parent;
}

void CheckParent(const fs::path& target) {
  std::error_code ec;
  const fs::path parent = ParentOf(target);
  if (!fs::is_directory(parent, ec)) {
    throw InputError(target.string(),
                     "cannot be written: folder " + parent.string() + " does not exist");
  }
  if (access(parent.c_str(), W_OK) != 0) {
    throw InputError(target.string(),
                     "cannot be written: folder " + parent.string() + " is not writable");
  }
}

}  // namespace

fs::path TemporarySibling(const fs::path& target, const std::string& suffix) {
  const fs::path abs = Absolute(target);
  std::string stem = abs.filename().string();
  if (!suffix.empty() && stem.size() > suffix.size() &&
      stem.compare(stem.size() - suffix.size(), suffix.size(), suffix) == 0) {
    stem.resize(stem.size() - suffix.size());
  }
  return abs.parent_path() / ("." + stem + ".tmp-" + std::to_string(getpid()) + "-" +
                              std::to_string(temp_counter++) + suffix);
}

void WriteFileAtomically(const fs::path& path, const void* data, std::size_t size) {
  CheckParent(path);
  const fs::path temp = TemporarySibling(path, path.extension().string());
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    if (!out) {
      throw InputError(path.string(), std::string("cannot be written: ") + std::strerror(errno));
    }
    out.write(static_cast<const char*>(data), static_cast<std::streamsize>(size));
    out.flush();
    if (!out) {
      out.close();
      std::error_code ec;
      fs::remove(temp, ec);
      throw InputError(path.string(), "write failed (disk full?)");
    }
  }
  std::error_code ec;
  fs::rename(temp, path, ec);
  if (ec) {
    fs::remove(temp, ec);
    throw InputError(path.string(), "cannot be written: " + ec.message());
  }
}

void CheckOutputTarget(const fs::path& output, const std::vector<fs::path>& inputs) {
  if (output.empty()) throw InputError("--output", "is empty");
  CheckParent(output);
  const fs::path out_abs = Absolute(output);
  for (const fs::path& input : inputs) {
    if (input.empty()) continue;
    const fs::path in_abs = Absolute(input);
    if (IsWithin(in_abs, out_abs) || IsWithin(out_abs, in_abs)) {
      throw InputError(output.string(),
                       "would overwrite or sit inside the input " + input.string());
    }
  }
}

OutputFolder::OutputFolder(fs::path target, const std::vector<fs::path>& inputs)
    : target_(WithoutTrailingSeparators(std::move(target))) {
  CheckOutputTarget(target_, inputs);
  std::error_code ec;
  if (fs::exists(target_, ec)) {
    if (!fs::is_directory(target_, ec)) {
      throw InputError(target_.string(),
                       "exists and is not a folder; remove it or choose "
                       "another output");
    }
    for (const auto& entry : fs::directory_iterator(target_, ec)) {
      const std::string name = entry.path().filename().string();
      if (!entry.is_regular_file() || !IsCmotionOutputName(name)) {
        throw InputError(target_.string(), "exists and holds '" + name +
                                               "', which cmotion did not write; remove it or "
                                               "choose another output");
      }
    }
  }
  staging_ = TemporarySibling(target_, "");
  if (!fs::create_directory(staging_, ec) || ec) {
    throw InputError(target_.string(), "cannot be written: " + ec.message());
  }
}

OutputFolder::~OutputFolder() {
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(staging_, ec);
  }
}

void OutputFolder::Commit() {
  std::error_code ec;
  fs::path old;
  if (fs::exists(target_, ec)) {
    old = TemporarySibling(target_, ".old");
    fs::rename(target_, old, ec);
    if (ec) {
      throw InputError(target_.string(), "cannot replace the old output: " + ec.message());
    }
  }
  fs::rename(staging_, target_, ec);
  if (ec) {
    if (!old.empty()) fs::rename(old, target_, ec);
    throw InputError(target_.string(), "cannot be written: " + ec.message());
  }
  committed_ = true;
  if (!old.empty()) fs::remove_all(old, ec);
}

OutputFile::OutputFile(fs::path target, const std::vector<fs::path>& inputs)
    : target_(std::move(target)) {
  CheckOutputTarget(target_, inputs);
  std::error_code ec;
  if (fs::exists(target_, ec) && !fs::is_regular_file(target_, ec)) {
    throw InputError(target_.string(), "exists and is not a file");
  }
  staging_ = TemporarySibling(target_, target_.extension().string());
}

OutputFile::~OutputFile() {
  if (!committed_) {
    std::error_code ec;
    fs::remove(staging_, ec);
  }
}

void OutputFile::Commit() {
  std::error_code ec;
  if (!fs::exists(staging_, ec)) {
    throw InputError(target_.string(), "nothing was written");
  }
  fs::rename(staging_, target_, ec);
  if (ec) {
    throw InputError(target_.string(), "cannot be written: " + ec.message());
  }
  committed_ = true;
}

}  // namespace cmotion
