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

/// Throws InputError unless `output` may be written: its parent folder exists,
/// `output` is none of `inputs` (nor a link to one, nor the same file under
/// another name), does not contain them or the current folder, and is not
/// inside an input folder. No --force overrides it.
void CheckOutputTarget(const std::filesystem::path& output,
                       const std::vector<std::filesystem::path>& inputs);

/// The marker every output folder holds: its first line names cmotion, the
/// others list, one relative path a line, every file and folder it wrote.
inline constexpr const char* kOutputMarker = ".cmotion-output";

/// Throws InputError unless an output folder may be written at `output`
/// (CheckOutputTarget, and then): nothing is there, an empty folder is
/// there, or a folder that cmotion wrote (its marker lists everything in
/// it). With `force`, any folder (still never one that is or holds an
/// input). A file at `output` is always refused.
void CheckOutputFolder(const std::filesystem::path& output,
                       const std::vector<std::filesystem::path>& inputs, bool force = false);

/// Throws InputError unless a single output file may be written at `output`
/// (CheckOutputTarget, and then): nothing is there, an empty file, or a file
/// that carries cmotion's mark (CarriesMark: a picture or video cmotion
/// wrote). With `force`, any regular file (still never an input). A folder
/// at `output` is always refused.
void CheckOutputFile(const std::filesystem::path& output,
                     const std::vector<std::filesystem::path>& inputs, bool force = false);

/// A folder of outputs built under a temporary name; CheckOutputFolder
/// decides whether an existing folder at the target may be replaced.
/// Commit() writes the marker and moves the folder into place.
class OutputFolder {
 public:
  OutputFolder(std::filesystem::path target, const std::vector<std::filesystem::path>& inputs = {},
               bool force = false);
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  /// The temporary folder to write into.
  const std::filesystem::path& staging() const { return staging_; }
  /// staging() / name.
  std::filesystem::path operator/(const std::string& name) const { return staging_ / name; }
  const std::filesystem::path& target() const { return target_; }

  /// Writes the marker listing what the staging folder holds and moves it
  /// to the target (replacing an old output).
  void Commit();

 private:
  std::filesystem::path target_;
  std::filesystem::path staging_;
  bool committed_ = false;
};

/// One output file (a video, a picture) written under a temporary name with
/// the same extension, renamed into place on Commit(); CheckOutputFile
/// decides whether an existing file may be replaced (`force`).
class OutputFile {
 public:
  OutputFile(std::filesystem::path target, const std::vector<std::filesystem::path>& inputs = {},
             bool force = false);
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
