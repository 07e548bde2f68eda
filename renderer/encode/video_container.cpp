#include <fcntl.h>
#include <ndrender/encode/video_container.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <vector>

namespace ndr {

namespace {

// Reads of a file by offset (pread), with a small buffer for the GIF's many little blocks.
class FileBytes {
 public:
  explicit FileBytes(int fd) : fd_(fd) {
    struct stat st {};
    if (::fstat(fd, &st) == 0) size_ = static_cast<std::uint64_t>(st.st_size);
  }
  std::uint64_t size() const { return size_; }

  // `n` bytes at `offset`, or false when the file ends (or a read fails) first.
  bool read(std::uint64_t offset, void* into, std::size_t n) {
    if (offset > size_ || n > size_ - offset) return false;
    auto* out = static_cast<unsigned char*>(into);
    while (n > 0) {
      if (offset < start_ || offset >= start_ + buffered_) {
        if (!fill(offset)) return false;
      }
      const std::size_t at = static_cast<std::size_t>(offset - start_);
      const std::size_t piece = std::min(n, buffered_ - at);
      std::memcpy(out, buffer_.data() + at, piece);
      out += piece;
      offset += piece;
      n -= piece;
    }
    return true;
  }
  int byte(std::uint64_t offset) {
    unsigned char b = 0;
    return read(offset, &b, 1) ? b : -1;
  }

 private:
  bool fill(std::uint64_t offset) {
    for (;;) {
      const ssize_t got = ::pread(fd_, buffer_.data(), buffer_.size(), static_cast<off_t>(offset));
      if (got < 0 && errno == EINTR) continue;
      if (got <= 0) return false;
      start_ = offset;
      buffered_ = static_cast<std::size_t>(got);
      return true;
    }
  }

  int fd_;
  std::uint64_t size_ = 0;
  std::array<unsigned char, 1 << 16> buffer_{};
  std::uint64_t start_ = 0;
  std::size_t buffered_ = 0;
};

std::uint64_t big_endian(const unsigned char* p, int bytes) {
  std::uint64_t v = 0;
  for (int i = 0; i < bytes; ++i) v = (v << 8) | p[i];
  return v;
}

std::string of_size(const FileBytes& file) {
  return " (the file has " + std::to_string(file.size()) + " bytes)";
}

bool is_box_type(const unsigned char* t) {
  for (int i = 0; i < 4; ++i) {
    if (t[i] < 0x20 || t[i] > 0x7E) return false;
  }
  return true;
}

// ISO base media (mp4) and QuickTime (mov): the top-level boxes.
std::optional<std::string> iso_media_problem(FileBytes& file) {
  bool moov = false, mdat = false;
  for (std::uint64_t offset = 0; offset < file.size();) {
    unsigned char h[16];
    const std::string at = " at byte " + std::to_string(offset);
    if (!file.read(offset, h, 8)) return "truncated inside a box header" + at + of_size(file);
    if (!is_box_type(h + 4)) return "no box" + at + " (a type that is not 4 letters)";
    const std::string type(reinterpret_cast<const char*>(h + 4), 4);
    std::uint64_t size = big_endian(h, 4);
    std::uint64_t header = 8;
    if (size == 1) {
      if (!file.read(offset + 8, h + 8, 8)) return "truncated inside the " + type + " box" + at;
      size = big_endian(h + 8, 8);
      header = 16;
    } else if (size == 0) {
      size = file.size() - offset;  // "to the end of the file"
    }
    if (size < header) return "the " + type + " box" + at + " has an invalid size";
    if (size > file.size() - offset) {
      return "truncated inside the " + type + " box" + at + of_size(file);
    }
    moov = moov || type == "moov";
    mdat = mdat || type == "mdat";
    offset += size;
  }
  if (file.size() == 0) return std::string("empty file");
  if (!mdat) return std::string("no mdat box (the frames)");
  if (!moov) return std::string("no moov box (the index, written last)");
  return std::nullopt;
}

// An EBML variable-length integer at `offset`: its value and length; `keep_marker` for IDs.
struct Vint {
  std::uint64_t value = 0;
  int length = 0;
  bool unknown = false;  // a size of all ones: "unknown"
};
std::optional<Vint> read_vint(FileBytes& file, std::uint64_t offset, bool keep_marker) {
  const int first = file.byte(offset);
  if (first <= 0) return std::nullopt;  // end of file, or a 0 byte (no length marker)
  Vint v;
  v.length = 1;
  while (!(first & (0x80 >> (v.length - 1)))) ++v.length;
  if (v.length > 8 || (keep_marker && v.length > 4)) return std::nullopt;
  unsigned char bytes[8];
  if (!file.read(offset, bytes, static_cast<std::size_t>(v.length))) return std::nullopt;
  if (!keep_marker) bytes[0] &= static_cast<unsigned char>(0xFF >> v.length);
  v.value = big_endian(bytes, v.length);
  v.unknown = !keep_marker && v.value == (std::uint64_t(1) << (7 * v.length)) - 1;
  return v;
}

struct Element {
  std::uint64_t id = 0;
  std::uint64_t data = 0;  // where its data starts
  std::uint64_t size = 0;
  bool unknown_size = false;
};
std::optional<Element> read_element(FileBytes& file, std::uint64_t offset) {
  const std::optional<Vint> id = read_vint(file, offset, true);
  if (!id) return std::nullopt;
  const std::optional<Vint> size = read_vint(file, offset + id->length, false);
  if (!size) return std::nullopt;
  return Element{id->value, offset + id->length + size->length, size->value, size->unknown};
}

// Matroska (webm).
std::optional<std::string> webm_problem(FileBytes& file) {
  constexpr std::uint64_t kEbml = 0x1A45DFA3, kSegment = 0x18538067, kTracks = 0x1654AE6B,
                          kCluster = 0x1F43B675;
  if (file.size() == 0) return std::string("empty file");
  const std::optional<Element> ebml = read_element(file, 0);
  if (!ebml || ebml->id != kEbml || ebml->unknown_size) {
    return std::string("it does not start with an EBML header");
  }
  const std::uint64_t segment_at = ebml->data + ebml->size;
  const std::optional<Element> segment = read_element(file, segment_at);
  if (!segment || segment->id != kSegment) {
    return "no Segment after the EBML header" + of_size(file);
  }
  if (segment->unknown_size) {
    return std::string("the Segment's size was never written (the muxer did not finish)");
  }
  const std::uint64_t end = segment->data + segment->size;
  if (end != file.size()) {
    return "the Segment ends at byte " + std::to_string(end) + of_size(file);
  }
  bool tracks = false, cluster = false;
  for (std::uint64_t offset = segment->data; offset < end;) {
    const std::optional<Element> e = read_element(file, offset);
    const std::string at = " at byte " + std::to_string(offset);
    if (!e) return "no element" + at + " of the Segment";
    if (e->unknown_size) return "an element of unknown size" + at + " (the muxer did not finish)";
    if (e->data > end || e->size > end - e->data) {
      return "the element" + at + " runs past the Segment's end";
    }
    tracks = tracks || e->id == kTracks;
    cluster = cluster || e->id == kCluster;
    offset = e->data + e->size;
  }
  if (!tracks) return std::string("no Tracks in the Segment");
  if (!cluster) return std::string("no Cluster (frames) in the Segment");
  return std::nullopt;
}

// The sub-blocks from `offset` up to their 0 terminator: where they end, or nullopt.
std::optional<std::uint64_t> skip_sub_blocks(FileBytes& file, std::uint64_t offset) {
  for (;;) {
    const int n = file.byte(offset);
    if (n < 0) return std::nullopt;
    ++offset;
    if (n == 0) return offset;
    offset += static_cast<std::uint64_t>(n);
  }
}

std::uint64_t colour_table_bytes(int flags) {
  return (flags & 0x80) ? 3ull << ((flags & 7) + 1) : 0;
}

// GIF.
std::optional<std::string> gif_problem(FileBytes& file) {
  unsigned char h[13];
  if (file.size() == 0) return std::string("empty file");
  if (!file.read(0, h, sizeof h) ||
      (std::memcmp(h, "GIF87a", 6) != 0 && std::memcmp(h, "GIF89a", 6) != 0)) {
    return std::string("it does not start with a GIF header");
  }
  std::uint64_t offset = 13 + colour_table_bytes(h[10]);
  int images = 0;
  for (;;) {
    const std::string at = " at byte " + std::to_string(offset);
    const int block = file.byte(offset);
    if (block < 0) return "truncated before its trailer" + of_size(file);
    if (block == 0x3B) {
      if (offset + 1 != file.size()) {
        return std::to_string(file.size() - offset - 1) + " bytes follow its trailer";
      }
      if (images == 0) return std::string("no image");
      return std::nullopt;
    }
    std::optional<std::uint64_t> next;
    if (block == 0x21) {
      next = skip_sub_blocks(file, offset + 2);  // introducer, label, sub-blocks
    } else if (block == 0x2C) {
      unsigned char d[10];
      if (!file.read(offset, d, sizeof d)) return "truncated inside an image" + at + of_size(file);
      // Descriptor, local palette, LZW minimum code size, then the data's sub-blocks.
      next = skip_sub_blocks(file, offset + 10 + colour_table_bytes(d[9]) + 1);
      ++images;
    } else {
      return "an unknown block" + at;
    }
    if (!next) return "truncated inside a block" + at + of_size(file);
    offset = *next;
  }
}

}  // namespace

std::optional<std::string> video_container_problem(int fd, VideoFormat format) {
  FileBytes file(fd);
  switch (format) {
    case VideoFormat::kMp4:
    case VideoFormat::kMov:
      return iso_media_problem(file);
    case VideoFormat::kWebm:
      return webm_problem(file);
    case VideoFormat::kGif:
      return gif_problem(file);
  }
  return std::nullopt;
}

std::optional<std::string> video_file_problem(const std::filesystem::path& path,
                                              VideoFormat format) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) return "cannot open it: " + std::string(std::strerror(errno));
  std::optional<std::string> problem = video_container_problem(fd, format);
  ::close(fd);
  return problem;
}

}  // namespace ndr
