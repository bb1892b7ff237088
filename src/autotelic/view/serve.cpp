#include "autotelic/view/serve.hpp"

#include <arpa/inet.h>
#include <httplib.h>
#include <signal.h>

#include <fstream>
#include <sstream>
#include <thread>

#include "autotelic/io/atomic_file.hpp"
#include "autotelic/view/serve_page.hpp"
#include "autotelic/view/serve_paths.hpp"

namespace autotelic::view {
namespace fs = std::filesystem;
namespace {

using Clock = std::chrono::steady_clock;

constexpr std::size_t kServeThreads = 32;

// The page may load only what the program serves: its own script and styles, data: images.
constexpr const char* kPolicy =
    "default-src 'none'; script-src 'self'; style-src 'self'; img-src 'self' data:; connect-src 'self'; "
    "base-uri 'none'; form-action 'none'; frame-ancestors 'none'";

const char* content_type(const fs::path& file) {
  const std::string ext = file.extension().string();
  if (ext == ".html") return "text/html; charset=utf-8";
  if (ext == ".json") return "application/json";
  if (ext == ".png") return "image/png";
  if (ext == ".svg") return "image/svg+xml";
  return "text/plain; charset=utf-8";  // csv, toml, tsv, txt, log and anything else: shown, never run
}

// The host part of a Host header: "localhost:8765" -> "localhost", "[::1]:8765" -> "::1".
std::string host_name(const std::string& header) {
  if (!header.empty() && header.front() == '[') {
    const std::size_t close = header.find(']');
    return close == std::string::npos ? header : header.substr(1, close - 1);
  }
  return header.substr(0, header.find(':'));
}

// The path of a request target, without its query: "/api/trials?run=seed-1" -> "/api/trials".
std::string target_path(const std::string& target) { return target.substr(0, target.find('?')); }

}  // namespace

bool is_loopback_host(const std::string& host) {
  if (host == "localhost" || host == "ip6-localhost") return true;
  in_addr v4{};
  if (inet_pton(AF_INET, host.c_str(), &v4) == 1) return (ntohl(v4.s_addr) >> 24) == 127;
  in6_addr v6{};
  return inet_pton(AF_INET6, host.c_str(), &v6) == 1 && IN6_IS_ADDR_LOOPBACK(&v6);
}

struct PageServer::Impl {
  ServedFolder folder;
  const LiveHub* hub = nullptr;
  std::string bound_host;
  httplib::Server server;
  std::thread thread;
  std::atomic<bool> listen_returned{false};
  std::atomic<long long> index_requests{0};
  std::atomic<Clock::rep> last_index{0};  ///< Clock ticks of the last index request (0: none)

  bool host_allowed(const httplib::Request& req) const {
    if (!is_loopback_host(bound_host)) return true;  // --host chose to be reachable from elsewhere
    const std::string name = host_name(req.get_header_value("Host"));
    return is_loopback_host(name) || name == bound_host;
  }

  void answer(const httplib::Request& req, httplib::Response& res) {
    res.set_header("Cache-Control", "no-store");
    res.set_header("X-Content-Type-Options", "nosniff");
    res.set_header("Content-Security-Policy", kPolicy);
    if (!host_allowed(req)) {
      res.status = 403;
      res.set_content("forbidden\n", "text/plain");
      return;
    }
    const std::string path = target_path(req.target);
    if (path == "/" || path == "/index.html") return res.set_content(std::string(page_html()), "text/html");
    if (path == "/serve.js") return res.set_content(std::string(page_js()), "text/javascript");
    if (path == "/serve.css") return res.set_content(std::string(page_css()), "text/css");
    if (path == "/api/index") {
      ++index_requests;
      last_index.store(Clock::now().time_since_epoch().count());
      return res.set_content(index_json(folder, hub), "application/json");
    }
    if (path == "/api/trials") {
      std::string csv;
      if (run_trials_csv(folder, hub, req.get_param_value("run"), csv))
        return res.set_content(csv, "text/csv; charset=utf-8");
    } else if (path == "/api/frame") {
      const LiveFeed* feed = hub != nullptr ? hub->find(req.get_param_value("run")) : nullptr;
      const std::string json = feed != nullptr ? frame_json(*feed) : "";
      if (!json.empty()) return res.set_content(json, "application/json");
    } else if (path.rfind("/files/", 0) == 0) {
      std::error_code ec;
      const fs::path root = fs::canonical(folder.dir, ec);
      const std::optional<fs::path> file =
          ec ? std::nullopt : served_file(root, std::string_view(path).substr(7));
      std::string bytes;
      if (file && io::read_file(file->string(), bytes).empty())
        return res.set_content(bytes, content_type(*file));
    }
    res.status = 404;
    res.set_content("not found\n", "text/plain");
  }
};

PageServer::PageServer(ServedFolder folder, const LiveHub* hub) : impl_(std::make_unique<Impl>()) {
  impl_->folder = std::move(folder);
  impl_->hub = hub;
  httplib::Server& s = impl_->server;
  // Each open connection holds a worker until it closes: a browser keeps several open (keep-alive), so the
  // pool is larger than the library's default of 8, and an idle connection is let go after 2 s.
  s.new_task_queue = [] { return new httplib::ThreadPool(kServeThreads); };
  s.set_keep_alive_timeout(2);
  s.set_read_timeout(5, 0);
  s.set_write_timeout(5, 0);
  s.set_payload_max_length(64 * 1024);  // GET only: no request needs a body
  s.Get(".*", [impl = impl_.get(), this](const httplib::Request& req, httplib::Response& res) {
    ++requests_;
    impl->answer(req, res);
  });
  s.set_exception_handler([](const httplib::Request&, httplib::Response& res, std::exception_ptr) {
    res.status = 500;
    res.set_content("internal error\n", "text/plain");
  });
}

PageServer::~PageServer() { stop(); }

std::string PageServer::bind(const std::string& host, int port) {
  // A browser that goes away mid-answer makes a write fail; Debian's library writes without MSG_NOSIGNAL,
  // so the failed write's SIGPIPE is ignored rather than left to end the process (and the run).
  ::signal(SIGPIPE, SIG_IGN);
  impl_->bound_host = host;
  if (port == 0) {
    port_ = impl_->server.bind_to_any_port(host);
    if (port_ > 0) return "";
  } else if (impl_->server.bind_to_port(host, port)) {
    port_ = port;
    return "";
  }
  return "cannot listen on " + host + " port " + std::to_string(port) +
         " (in use, or not an address of this machine)";
}

void PageServer::start() {
  impl_->thread = std::thread([impl = impl_.get()] {
    impl->server.listen_after_bind();
    impl->listen_returned = true;
  });
  // stop() before the thread listens would not reach it: wait until it does.
  while (!impl_->server.is_running() && !impl_->listen_returned)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
}

void PageServer::stop() {
  if (!impl_->thread.joinable()) return;
  impl_->server.stop();
  impl_->thread.join();
}

void PageServer::let_pages_see_the_end(std::chrono::milliseconds most) {
  const Clock::rep last = impl_->last_index.load();
  if (last == 0 || Clock::now() - Clock::time_point(Clock::duration(last)) > std::chrono::seconds(5)) return;
  const long long seen = impl_->index_requests.load();
  const auto until = Clock::now() + most;
  while (impl_->index_requests.load() == seen && Clock::now() < until)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
}

}  // namespace autotelic::view
