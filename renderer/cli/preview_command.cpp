// `ndrender preview SCENE [--port P]`: the scene's interactive viewer (export/html_exporter.h),
// served on http://127.0.0.1:P/ (preview/preview_server.h) and reloaded in the browser whenever
// the scene file, or a file it reads, changes (preview/scene_watch.h). A scene that does not load
// shows its error — the one line `ndrender check` would print — in the page, over the last good
// picture, and on the terminal; fixing the file brings the page back. Ctrl-C (or SIGTERM) stops
// it at once, exit 0.
#include <ndrender/cli/commands.h>
#include <ndrender/cli/message.h>
#include <ndrender/cli/number_option.h>
#include <ndrender/core/error.h>
#include <ndrender/export/html_exporter.h>
#include <ndrender/preview/preview_server.h>
#include <ndrender/preview/scene_watch.h>
#include <ndrender/scene/scene_files.h>
#include <ndrender/scene/scene_loader.h>
#include <ndrender/scene/scene_parser.h>
#include <pthread.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <memory>
#include <string>
#include <thread>

namespace ndr::cli {

namespace {

struct PreviewOptions {
  std::string scene;
  int port = 8000;
};

// How often the files are looked at: a change shows in the browser within about half a second
// (this, and the page's own poll of /state every 300 ms).
constexpr auto kWatchInterval = std::chrono::milliseconds(200);

// Loads the scene into the server: its page, or its error line (also on the terminal). The watch
// then follows the files the scene reads now.
void load_into(const std::string& path, PreviewServer& server, SceneWatch& watch) {
  try {
    const Scene scene = load_scene(path);
    server.publish(viewer_html(scene, ViewerOptions{}));
    watch.record(scene_data_files(parse_scene_file(path)));
    std::printf("ndrender preview: %s loaded\n", printable(path, 200).c_str());
    std::fflush(stdout);
  } catch (const Error& e) {
    const std::string line = message_line(kErrorHead, e.what());
    server.publish_error(line.substr(0, line.size() - 1));  // without its newline
    std::fputs(line.c_str(), stderr);
  }
}

void run_preview(const PreviewOptions& o) {
  // Every thread started from here blocks the stop signals, so that the sigwait below takes them.
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGINT);
  sigaddset(&stop_signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);

  PreviewServer server(o.port);
  SceneWatch watch(o.scene);
  load_into(o.scene, server, watch);
  std::printf("ndrender preview: serving %s at http://127.0.0.1:%d/ (Ctrl-C stops)\n",
              printable(o.scene, 200).c_str(), server.port());
  std::fflush(stdout);

  std::atomic<bool> stopping{false};
  std::thread http([&server] { server.run(); });
  std::thread watcher([&] {
    while (!stopping.load()) {
      std::this_thread::sleep_for(kWatchInterval);
      if (!stopping.load() && watch.changed()) load_into(o.scene, server, watch);
    }
  });
  int signal = 0;
  sigwait(&stop_signals, &signal);
  stopping = true;
  server.stop();
  http.join();
  watcher.join();
  pthread_sigmask(SIG_UNBLOCK, &stop_signals, nullptr);
  std::printf("ndrender preview: stopped\n");
}

}  // namespace

void add_preview_command(CLI::App& app, CommandResult&) {
  CLI::App* preview = app.add_subcommand(
      "preview", "Serve the scene's interactive viewer on 127.0.0.1 and reload it on every edit");
  auto options = std::make_shared<PreviewOptions>();
  preview->add_option("scene", options->scene, "The scene file")->required();
  add_integer_option(*preview, "--port", options->port,
                     "The port on 127.0.0.1 (0: any free port, printed)", {0, 65535});
  preview->callback([options] { run_preview(*options); });
}

}  // namespace ndr::cli
