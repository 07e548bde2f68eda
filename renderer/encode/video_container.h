#pragma once
// video_container_problem: whether a video file that ffmpeg says it finished is whole, read by
// this project's own code (no ffprobe), before it is renamed into place. ffmpeg can exit 0 with a
// file it could not finish (a full disk while it writes the trailer: an mp4 without its index, a
// 0-byte webm), so its exit status alone proves nothing.
//
//   .mp4, .mov  ISO base media / QuickTime: the top-level boxes (32-bit size · type, a 64-bit size
//               when the size is 1) follow one another from byte 0 to exactly the file's end,
//               among them an `mdat` (the frames) and a `moov` (the index, written last or, with
//               +faststart, moved to the front once everything else was written).
//   .webm       Matroska/EBML: an EBML header, then a Segment whose size was written (ffmpeg
//               writes it at the very end) and ends exactly at the file's end, holding Tracks and
//               at least one Cluster; every element of the Segment has a known size and they
//               follow one another to its end.
//   .gif        "GIF87a" or "GIF89a", the screen descriptor and its palette, then blocks
//               (extensions, images: their sub-blocks walked one by one) up to the 0x3B trailer,
//               which is the file's last byte; at least one image.
//
// Cost: mp4, mov and webm read only element headers (a few reads whatever the size); a GIF is
// walked block by block (its image data is 255-byte sub-blocks), one sequential pass.

#include <ndrender/encode/video_format.h>

#include <filesystem>
#include <optional>
#include <string>

namespace ndr {

// nullopt when the open file `fd` (read with pread, from byte 0) is a whole file of `format`;
// else what is wrong, one line: "no moov box (the index)", "the Segment's size was never written",
// "truncated inside the mdat box at byte 48 (the file has 151 000 bytes)", "empty file".
std::optional<std::string> video_container_problem(int fd, VideoFormat format);
// The same for a file by its name ("cannot open it: …" when it cannot be opened).
std::optional<std::string> video_file_problem(const std::filesystem::path& path,
                                              VideoFormat format);

}  // namespace ndr
