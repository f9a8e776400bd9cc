// cmotion's mark on the single files it writes (a picture, a video): a PNG
// text chunk, a GIF comment, an MP4's comment or an AVI's software tag. An
// existing file is replaced only when it carries the mark (or with --force);
// the files of an output folder are vouched for by its marker instead.
#pragma once

#include <filesystem>
#include <vector>

namespace cmotion {

/// The text of the mark.
inline constexpr const char* kMarkText = "cmotion";

/// `png` (an encoded PNG) with a tEXt chunk "Software" = kMarkText after
/// its header.
std::vector<unsigned char> WithPngMark(const std::vector<unsigned char>& png);

/// The GIF comment extension that carries the mark (written after the
/// screen descriptor).
std::vector<unsigned char> GifMarkExtension();

/// Writes the mark into an AVI file's software tag (its INFO list's ISFT,
/// which FFmpeg fills with its own name), in place, keeping its length.
/// False when the file has no such tag long enough for it.
bool MarkAviSoftware(const std::filesystem::path& avi);

/// Whether the file at `path` carries the mark, by its kind (its first
/// bytes): PNG, GIF, MP4 or AVI. Any other file does not.
bool CarriesMark(const std::filesystem::path& path);

}  // namespace cmotion
