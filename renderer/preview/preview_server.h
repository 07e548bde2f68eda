#pragma once
// PreviewServer: `ndrender preview`'s web server, on 127.0.0.1 only (cpp-httplib). It serves
// nothing but two things, both from memory:
//
//   GET /        the viewer page of the last scene that loaded (export/html_exporter.h), with a
//                small script that polls /state and reloads the page when the scene changes, and
//                shows the error line over the last good picture while the scene does not load;
//   GET /state   {"version": N, "error": "<the CLI's one line, or empty>"}.
//
// Every other request is a 404: no file of the disk is ever served, so no path ("/../etc/passwd",
// "%2e%2e/…") can reach one, and nothing is listed. stop() may be called from another thread (the
// signal thread of the preview command) and makes run() return at once.

#include <cstdint>
#include <memory>
#include <mutex>
#include <string>

namespace ndr {

class PreviewServer {
 public:
  // Binds 127.0.0.1:port (0: a free port). Throws OutputError when the port cannot be bound.
  explicit PreviewServer(int port);
  ~PreviewServer();
  PreviewServer(const PreviewServer&) = delete;
  PreviewServer& operator=(const PreviewServer&) = delete;

  int port() const { return port_; }
  // A new page: the scene loaded (version + 1, no error).
  void publish(std::string html);
  // The scene does not load: the page keeps its picture and shows `line`.
  void publish_error(std::string line);
  // Serves until stop().
  void run();
  void stop();

  // The script appended to the viewer page (before </body>), for a page of `version`.
  static std::string reload_script(std::uint64_t version);

 private:
  struct State {
    std::string page;  // the viewer page with the reload script
    std::uint64_t version = 0;
    std::string error;
  };
  State state() const;

  struct Http;
  std::unique_ptr<Http> http_;
  int port_ = 0;
  mutable std::mutex mutex_;
  State state_;
};

}  // namespace ndr
