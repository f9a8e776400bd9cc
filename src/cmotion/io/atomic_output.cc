#include "cmotion/io/atomic_output.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <set>

#include "cmotion/core/error.h"
#include "cmotion/io/output_mark.h"
#include "cmotion/io/temporaries.h"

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

constexpr const char* kMarkerHeader = "cmotion output folder";

// Everything below `folder`, files and folders, as sorted relative paths.
std::vector<std::string> ListTree(const fs::path& folder) {
  std::vector<std::string> names;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(folder, ec);
       !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    names.push_back(it->path().lexically_relative(folder).generic_string());
  }
  if (ec) throw InputError(folder.string(), "cannot be listed: " + ec.message());
  std::sort(names.begin(), names.end());
  return names;
}

// The paths a marker lists; empty when `path` is no cmotion marker.
std::set<std::string> ReadMarker(const fs::path& path) {
  std::set<std::string> listed;
  std::ifstream in(path);
  std::string line;
  if (!in || !std::getline(in, line) || line != kMarkerHeader) return listed;
  while (std::getline(in, line)) {
    if (!line.empty()) listed.insert(line);
  }
  return listed;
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
  RegisterTemporary(temp);
  struct Unregister {
    const fs::path& temp;
    ~Unregister() { UnregisterTemporary(temp); }
  } unregister{temp};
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
  WithoutInterruption([&] { fs::rename(temp, path, ec); });
  if (ec) {
    fs::remove(temp, ec);
    throw InputError(path.string(), "cannot be written: " + ec.message());
  }
}

void CheckOutputTarget(const fs::path& output, const std::vector<fs::path>& inputs) {
  if (output.empty()) throw InputError("--output", "is empty");
  CheckParent(output);
  const fs::path out_abs = Absolute(output);
  std::error_code ec;
  const fs::path here = fs::current_path(ec);
  if (!ec && IsWithin(Absolute(here), out_abs)) {
    throw InputError(output.string(), "contains the current folder; choose another output");
  }
  for (const fs::path& input : inputs) {
    if (input.empty()) continue;
    const fs::path in_abs = Absolute(input);
    if (IsWithin(in_abs, out_abs) || IsWithin(out_abs, in_abs) ||
        fs::equivalent(input, output, ec)) {
      throw InputError(output.string(),
                       "would overwrite or sit inside the input " + input.string());
    }
  }
}

void CheckOutputFolder(const fs::path& output, const std::vector<fs::path>& inputs, bool force) {
  const fs::path target = WithoutTrailingSeparators(output);
  CheckOutputTarget(target, inputs);
  RemoveStaleTemporaries(ParentOf(target));
  std::error_code ec;
  const fs::file_status status = fs::symlink_status(target, ec);
  if (!fs::exists(status)) return;
  if (fs::is_symlink(status)) {
    throw InputError(target.string(), "is a link; give the folder itself or another output");
  }
  if (!fs::is_directory(status)) {
    throw InputError(target.string(),
                     "exists and is not a folder; remove it or choose another output");
  }
  const std::vector<std::string> entries = ListTree(target);
  if (entries.empty() || force) return;
  const std::set<std::string> listed = ReadMarker(target / kOutputMarker);
  for (const std::string& name : entries) {
    if (name == kOutputMarker) continue;
    if (listed.count(name) == 0 || fs::is_symlink(fs::symlink_status(target / name, ec))) {
      throw InputError(target.string(),
                       "holds '" + name +
                           "', which cmotion did not write; remove it, choose "
                           "another output, or give --force to replace the folder");
    }
  }
}

void CheckOutputFile(const fs::path& output, const std::vector<fs::path>& inputs, bool force) {
  CheckOutputTarget(output, inputs);
  RemoveStaleTemporaries(ParentOf(output));
  std::error_code ec;
  const fs::file_status status = fs::status(output, ec);
  if (!fs::exists(status)) return;
  if (fs::is_directory(status)) {
    throw InputError(output.string(),
                     "is a folder; a file output never replaces one (choose another name)");
  }
  if (!fs::is_regular_file(status)) {
    throw InputError(output.string(), "exists and is not a regular file; choose another output");
  }
  if (force || (fs::file_size(output, ec) == 0 && !ec) || CarriesMark(output)) return;
  throw InputError(output.string(),
                   "exists and cmotion did not write it; remove it, choose another output, or "
                   "give --force to replace it");
}

OutputFolder::OutputFolder(fs::path target, const std::vector<fs::path>& inputs, bool force)
    : target_(WithoutTrailingSeparators(std::move(target))) {
  CheckOutputFolder(target_, inputs, force);
  std::error_code ec;
  staging_ = TemporarySibling(target_, "");
  RegisterTemporary(staging_);
  if (!fs::create_directory(staging_, ec) || ec) {
    UnregisterTemporary(staging_);
    throw InputError(target_.string(), "cannot be written: " + ec.message());
  }
}

OutputFolder::~OutputFolder() {
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(staging_, ec);
    UnregisterTemporary(staging_);
  }
}

void OutputFolder::Commit() {
  std::string marker = std::string(kMarkerHeader) + "\n";
  for (const std::string& name : ListTree(staging_)) marker += name + "\n";
  WriteFileAtomically(staging_ / kOutputMarker, marker.data(), marker.size());
  std::error_code ec;
  fs::path old;
  // Both renames or neither: an interruption waits for them.
  WithoutInterruption([&] {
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
    UnregisterTemporary(staging_);
  });
  if (!old.empty()) fs::remove_all(old, ec);
}

OutputFile::OutputFile(fs::path target, const std::vector<fs::path>& inputs, bool force)
    : target_(std::move(target)) {
  CheckOutputFile(target_, inputs, force);
  staging_ = TemporarySibling(target_, target_.extension().string());
  RegisterTemporary(staging_);
}

OutputFile::~OutputFile() {
  if (!committed_) {
    std::error_code ec;
    fs::remove(staging_, ec);
    UnregisterTemporary(staging_);
  }
}

void OutputFile::Commit() {
  std::error_code ec;
  if (!fs::exists(staging_, ec)) {
    throw InputError(target_.string(), "nothing was written");
  }
  WithoutInterruption([&] {
    fs::rename(staging_, target_, ec);
    if (ec) throw InputError(target_.string(), "cannot be written: " + ec.message());
    committed_ = true;
    UnregisterTemporary(staging_);
  });
}

}  // namespace cmotion
