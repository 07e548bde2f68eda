#include <httplib.h>
#include <ndrender/core/error.h>
#include <ndrender/preview/preview_server.h>

#include <utility>

namespace ndr {

namespace {

// A JSON string's content: quotes, backslashes and control characters escaped.
std::string json_escaped(const std::string& text) {
  std::string out;
  for (const char c : text) {
    const unsigned char u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (u < 0x20) {
      static const char kHex[] = "0123456789abcdef";
      out += "\\u00";
      out += kHex[u >> 4];
      out += kHex[u & 15];
    } else {
      out += c;
    }
  }
  return out;
}

// The page with the reload script before its closing body tag (or at its end).
std::string with_script(const std::string& html, const std::string& script) {
  const std::size_t at = html.rfind("</body>");
  if (at == std::string::npos) return html + script;
  return html.substr(0, at) + script + html.substr(at);
}

}  // namespace

struct PreviewServer::Http {
  httplib::Server server;
};

PreviewServer::PreviewServer(int port) : http_(std::make_unique<Http>()) {
  httplib::Server& server = http_->server;
  server.Get("/", [this](const httplib::Request&, httplib::Response& response) {
    response.set_header("Cache-Control", "no-store");
    response.set_content(state().page, "text/html; charset=utf-8");
  });
  server.Get("/state", [this](const httplib::Request&, httplib::Response& response) {
    const State s = state();
    response.set_header("Cache-Control", "no-store");
    response.set_content("{\"version\": " + std::to_string(s.version) + ", \"error\": \"" +
                             json_escaped(s.error) + "\"}",
                         "application/json");
  });
  server.set_error_handler([](const httplib::Request&, httplib::Response& response) {
    if (response.status == 404) response.set_content("not found\n", "text/plain");
  });
  const bool bound = port == 0 ? (port_ = server.bind_to_any_port("127.0.0.1")) > 0
                               : server.bind_to_port("127.0.0.1", port_ = port);
  if (!bound)
    throw OutputError("127.0.0.1:" + std::to_string(port),
                      "cannot listen there (the port is taken, or not allowed); expected a free "
                      "port, e.g. --port 0 for any");
}

PreviewServer::~PreviewServer() { stop(); }

PreviewServer::State PreviewServer::state() const {
  std::lock_guard lock(mutex_);
  return state_;
}

std::string PreviewServer::reload_script(std::uint64_t version) {
  // The viewer's own message line (window.ndrenderViewer.showMessage) carries the error. A reload
  // keeps the frame shown: it goes into the fragment (#frame=N), which the page reads on load.
  return R"(<script>
(function () {
  // ndrender preview: reload when the scene changes, show its error line while it does not load.
  const version = )" +
         std::to_string(version) + R"(;
  function show(text) {
    if (window.ndrenderViewer) window.ndrenderViewer.showMessage(text);
  }
  function reload() {
    const viewer = window.ndrenderViewer;
    const frame = viewer ? viewer.frame : null;
    if (frame !== null && frame !== undefined) {
      const rest = location.hash.replace(/^#/, '').split('&').filter(p => p && !p.startsWith('frame='));
      history.replaceState(null, '', '#' + ['frame=' + frame].concat(rest).join('&'));
    }
    location.reload();
  }
  async function poll() {
    try {
      const response = await fetch('/state', {cache: 'no-store'});
      const state = await response.json();
      if (state.version !== version) { reload(); return; }
      show(state.error);
    } catch (e) {
      show('ndrender preview: the server has stopped');
    }
    setTimeout(poll, 300);
  }
  setTimeout(poll, 300);
})();
</script>
)";
}

void PreviewServer::publish(std::string html) {
  std::lock_guard lock(mutex_);
  ++state_.version;
  state_.page = with_script(html, reload_script(state_.version));
  state_.error.clear();
}

void PreviewServer::publish_error(std::string line) {
  std::lock_guard lock(mutex_);
  state_.error = std::move(line);
}

void PreviewServer::run() { http_->server.listen_after_bind(); }

void PreviewServer::stop() { http_->server.stop(); }

}  // namespace ndr
