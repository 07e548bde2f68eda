// libFuzzer: the rotation keys reader of `ndrender interp rotation --keys K.json`. It is private
// to renderer/cli/interp_rotation_command.cpp, so the fuzzer runs the command itself, as main()
// does, on each input written to a scratch file, for each --method (the path through the keys is
// built and evaluated as well). The printed matrix goes to /dev/null.
#include <ndrender/cli/commands.h>

#include <CLI/CLI.hpp>
#include <cstdio>

#include "fuzz_support.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  if (!std::freopen("/dev/null", "w", stdout)) std::abort();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static ndr::fuzz::ScratchFile file("fuzz_keys.json");
  const std::string path = file.write(ndr::fuzz::bytes_of(data, size)).string();
  for (const char* method : {"geodesic", "catmull-rom", "bspline"}) {
    CLI::App app;
    ndr::cli::CommandResult result;
    CLI::App* interp = app.add_subcommand("interp");
    ndr::cli::add_interp_rotation_command(*interp, result);
    const char* argv[] = {"ndrender", "interp", "rotation", "--keys", path.c_str(),
                          "--at",     "0.5",    "--method", method};
    ndr::fuzz::accept_input_errors([&] { app.parse(static_cast<int>(std::size(argv)), argv); });
  }
  return 0;
}
