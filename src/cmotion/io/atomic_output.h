// Outputs that appear whole or not at all: everything is written under a
// temporary name beside the target and renamed into place on Commit(). An
// object destroyed before Commit() removes what it wrote.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace cmotion {

/// Writes `size` bytes to `path` via a temporary file in the same folder and
/// a rename. Throws InputError naming `path` when it cannot be written.
void WriteFileAtomically(const std::filesystem::path& path, const void* data, std::size_t size);

/// Throws InputError unless `output` may be written: its parent folder exists
/// and `output` is none of `inputs`, does not contain them and is not inside
/// an input folder.
void CheckOutputTarget(const std::filesystem::path& output,
                       const std::vector<std::filesystem::path>& inputs);

/// A folder of outputs built under a temporary name. An existing folder at
/// the target is replaced only if it is empty or holds nothing but files
/// cmotion writes (frame_*, mask_*, overlay_*, *.json, *.png, *.gif, ...);
/// anything else is refused before any work is done.
class OutputFolder {
 public:
  OutputFolder(std::filesystem::path target, const std::vector<std::filesystem::path>& inputs = {});
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  /// The temporary folder to write into.
  const std::filesystem::path& staging() const { return staging_; }
  /// staging() / name.
  std::filesystem::path operator/(const std::string& name) const { return staging_ / name; }
  const std::filesystem::path& target() const { return target_; }

  /// Moves the staging folder to the target (replacing an old output).
  void Commit();

 private:
  std::filesystem::path target_;
  std::filesystem::path staging_;
  bool committed_ = false;
};

/// One output file (a video, a picture) written under a temporary name with
/// the same extension, renamed into place on Commit().
class OutputFile {
 public:
  OutputFile(std::filesystem::path target, const std::vector<std::filesystem::path>& inputs = {});
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  const std::filesystem::path& staging() const { return staging_; }
  const std::filesystem::path& target() const { return target_; }
  void Commit();

 private:
  std::filesystem::path target_;
  std::filesystem::path staging_;
  bool committed_ = false;
};

/// A name for a temporary sibling of `target`, unique within this process:
/// ".<stem>.tmp-<pid>-<n><suffix>".
std::filesystem::path TemporarySibling(const std::filesystem::path& target,
                                       const std::string& suffix);

}  // namespace cmotion
