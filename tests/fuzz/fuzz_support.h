#pragma once
// What every fuzzer in tests/fuzz shares: the one accepted failure, and a scratch file for the
// readers that take a path.
//
// A reader given any bytes may return a value or throw ndr::InputError (a bad input, reported as
// one line and exit 2). Anything else — another exception, a crash, a sanitizer report, a hang —
// is a bug: an exception other than InputError leaves LLVMFuzzerTestOneInput, std::terminate
// aborts, and libFuzzer saves the input as a crash.

#include <ndrender/core/error.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

namespace ndr::fuzz {

inline std::string_view bytes_of(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// Runs `read`; an InputError is an accepted outcome, every other exception escapes.
template <class Read>
void accept_input_errors(Read&& read) {
  try {
    read();
  } catch (const InputError&) {
  }
}

// A bug the reader did not notice (an invariant of its result broken): abort, so that libFuzzer
// keeps the input.
inline void require(bool invariant) {
  if (!invariant) std::abort();
}

// A file in a private temporary folder (removed at exit), rewritten with each input, for the
// readers that only take a path.
class ScratchFile {
 public:
  explicit ScratchFile(const std::string& name) {
    std::string pattern = (std::filesystem::temp_directory_path() / "ndr_fuzz_XXXXXX").string();
    if (!::mkdtemp(pattern.data())) std::abort();
    folder_ = pattern;
    path_ = folder_ / name;
  }
  ~ScratchFile() {
    std::error_code ec;
    std::filesystem::remove_all(folder_, ec);
  }
  ScratchFile(const ScratchFile&) = delete;
  ScratchFile& operator=(const ScratchFile&) = delete;

  const std::filesystem::path& write(std::string_view bytes) {
    std::ofstream out(path_, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (!out.flush()) std::abort();
    return path_;
  }

 private:
  std::filesystem::path folder_, path_;
};

}  // namespace ndr::fuzz
