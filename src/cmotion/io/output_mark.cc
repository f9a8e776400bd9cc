#include "cmotion/io/output_mark.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>

namespace cmotion {
namespace fs = std::filesystem;
namespace {

constexpr char kPngSignature[] = "\x89PNG\r\n\x1a\n";
constexpr char kPngKeyword[] = "Software";
// How far from either end of a file the mark is looked for: a PNG's text
// chunk and a GIF's comment come first, an AVI's INFO list in its header, an
// MP4's metadata in its index at the end.
constexpr std::streamoff kSearchSpan = 64 * 1024;

std::uint32_t BigEndian32(const unsigned char* p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) |
         std::uint32_t{p[3]};
}

std::uint32_t LittleEndian32(const unsigned char* p) {
  return std::uint32_t{p[0]} | (std::uint32_t{p[1]} << 8) | (std::uint32_t{p[2]} << 16) |
         (std::uint32_t{p[3]} << 24);
}

// The CRC-32 a PNG chunk ends with (ISO 3309), over its type and data.
std::uint32_t Crc32(const std::string& bytes) {
  std::uint32_t crc = 0xffffffffu;
  for (const char c : bytes) {
    crc ^= static_cast<unsigned char>(c);
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
  }
  return crc ^ 0xffffffffu;
}

// `v` as 4 bytes, most significant first.
std::string BigEndianBytes(std::uint32_t v) {
  std::string out(4, '\0');
  for (int k = 0; k < 4; ++k) out[k] = static_cast<char>((v >> (24 - 8 * k)) & 0xff);
  return out;
}

// The PNG tEXt chunk's data: keyword, a zero byte, the text.
std::string PngMarkData() { return std::string(kPngKeyword) + '\0' + kMarkText; }

// `length` bytes of the file from `offset` (fewer at its end).
std::string ReadSpan(std::ifstream& in, std::streamoff offset, std::streamoff length) {
  std::string bytes(static_cast<std::size_t>(length), '\0');
  in.clear();
  in.seekg(offset);
  in.read(bytes.data(), length);
  bytes.resize(static_cast<std::size_t>(std::max<std::streamsize>(0, in.gcount())));
  return bytes;
}

// A PNG's text chunks before its image data, one of them the mark.
bool PngHasMark(const std::string& head) {
  const std::string mark = PngMarkData();
  std::size_t at = 8;
  while (at + 12 <= head.size()) {
    const auto* p = reinterpret_cast<const unsigned char*>(head.data() + at);
    const std::uint32_t length = BigEndian32(p);
    const std::string type = head.substr(at + 4, 4);
    if (type == "IDAT" || type == "IEND") return false;
    if (type == "tEXt" && length == mark.size() && head.compare(at + 8, length, mark) == 0)
      return true;
    at += 12 + static_cast<std::size_t>(length);
  }
  return false;
}

// Where `tag` (4 bytes) is followed by a 32-bit length and a zero-padded
// kMarkText, in `bytes`; an AVI's ISFT.
bool HasTaggedMark(const std::string& bytes, const std::string& tag) {
  for (std::size_t at = bytes.find(tag); at != std::string::npos; at = bytes.find(tag, at + 1)) {
    if (bytes.compare(at + 8, std::strlen(kMarkText), kMarkText) == 0) return true;
  }
  return false;
}

}  // namespace

std::vector<unsigned char> WithPngMark(const std::vector<unsigned char>& png) {
  // The signature (8 bytes) and IHDR (4 + 4 + 13 + 4) come first.
  constexpr std::size_t kAfterHeader = 33;
  if (png.size() < kAfterHeader || std::memcmp(png.data(), kPngSignature, 8) != 0) return png;
  const std::string data = PngMarkData();
  const std::string typed = "tEXt" + data;
  const std::string chunk = BigEndianBytes(static_cast<std::uint32_t>(data.size())) + typed +
                            BigEndianBytes(Crc32(typed));
  std::vector<unsigned char> out;
  out.reserve(png.size() + chunk.size());
  out.insert(out.end(), png.begin(), png.begin() + kAfterHeader);
  out.insert(out.end(), chunk.begin(), chunk.end());
  out.insert(out.end(), png.begin() + kAfterHeader, png.end());
  return out;
}

std::vector<unsigned char> GifMarkExtension() {
  // Introducer, comment label, one sub-block of the text, the terminator.
  std::string ext = "\x21\xfe";
  ext += static_cast<char>(std::strlen(kMarkText));
  ext += kMarkText;
  ext += '\0';
  return std::vector<unsigned char>(ext.begin(), ext.end());
}

bool MarkAviSoftware(const fs::path& avi) {
  std::fstream file(avi, std::ios::binary | std::ios::in | std::ios::out);
  if (!file) return false;
  std::string head(static_cast<std::size_t>(kSearchSpan), '\0');
  file.read(head.data(), kSearchSpan);
  head.resize(static_cast<std::size_t>(file.gcount()));
  const std::size_t at = head.find("ISFT");
  if (at == std::string::npos || at + 8 > head.size()) return false;
  const std::uint32_t length =
      LittleEndian32(reinterpret_cast<const unsigned char*>(head.data() + at + 4));
  const std::size_t n = std::strlen(kMarkText);
  if (length < n + 1) return false;
  std::string text(length, '\0');
  text.replace(0, n, kMarkText);
  file.clear();
  file.seekp(static_cast<std::streamoff>(at + 8));
  file.write(text.data(), static_cast<std::streamsize>(text.size()));
  return static_cast<bool>(file.flush());
}

bool CarriesMark(const fs::path& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) return false;
  const std::streamoff size = in.tellg();
  const std::string head = ReadSpan(in, 0, std::min(size, kSearchSpan));
  if (head.compare(0, 8, kPngSignature) == 0) return PngHasMark(head);
  if (head.compare(0, 6, "GIF87a") == 0 || head.compare(0, 6, "GIF89a") == 0) {
    const std::vector<unsigned char> ext = GifMarkExtension();
    return head.find(std::string(ext.begin(), ext.end())) != std::string::npos;
  }
  if (head.compare(0, 4, "RIFF") == 0 && head.compare(8, 4, "AVI ") == 0)
    return HasTaggedMark(head, "ISFT");
  if (head.compare(4, 4, "ftyp") == 0) {
    // The comment's atom (©cmt) holds a data atom: size, "data", type, locale, text.
    const std::string tail =
        ReadSpan(in, std::max<std::streamoff>(0, size - kSearchSpan), std::min(size, kSearchSpan));
    const std::string atom =
        "\xa9"
        "cmt";
    for (const std::string* bytes : {&tail, &head}) {
      for (std::size_t at = bytes->find(atom); at != std::string::npos;
           at = bytes->find(atom, at + 1)) {
        if (bytes->compare(at + 4 + 16, std::strlen(kMarkText), kMarkText) == 0) return true;
      }
    }
  }
  return false;
}

}  // namespace cmotion
