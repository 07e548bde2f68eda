#pragma once
// PovrayRunner: render .pov frames to PNG with the POV-Ray executable, several at a time,
// headless:  povray +I<frame>.pov +O- +W<w> +H<h> -D -V +A0.3 +FN +WT<threads>
//   -D: no display (the system povray.ini turns it on), -V: no progress spam, +A0.3: adaptive
//   anti-aliasing, +FN: 8-bit PNG, +O-: the PNG to standard output. povray runs in the frame's
//   folder, so its file-I/O security ("restricted": read/write in the working folder) never gets
//   in the way.
// Each PNG goes to an AtomicFile's descriptor (core/atomic_file.h) given to povray as its standard
// output, its messages to an anonymous memory file; the PNG is renamed into place only when povray
// succeeded and the PNG decodes completely at the right size, so a failed, interrupted or
// out-of-space render leaves no broken frame, and nothing is opened by a guessable name.
//
// Which povray: $NDRENDER_POVRAY if set, else `povray` on $PATH.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace ndr {

struct PovrayJob {
  int frame = 0;
  std::filesystem::path pov;  // input scene
  std::filesystem::path png;  // output frame (same folder as the scene)
};

struct PovrayOptions {
  int width = 0;
  int height = 0;
  int parallel = 0;                           // povray processes at once; 0 = one per core
  std::vector<std::string> quality{"+A0.3"};  // anti-aliasing switches (tests ask for more)
};

// The povray executable, or nullopt when there is none.
std::optional<std::filesystem::path> find_povray();

// Renders every job, `parallel` at a time (core/parallel_for.h). Throws OutputError "--render:
// povray not found …" when find_povray() finds nothing (core/external_program.h's
// require_program), and OutputError naming the first failed frame and povray's own message (plus
// how many other frames failed) when any frame fails; the frames that succeeded are kept.
void run_povray(const std::vector<PovrayJob>& jobs, const PovrayOptions& options);

// POV-Ray's message in a log (its stderr): the error lines, joined into one line.
std::string povray_error_message(const std::string& log);

}  // namespace ndr
