#pragma once
// Helpers of the tests of the browser page's server (serve_test, serve_browser_test): the autotelic binary
// started in the background with its stderr in a file, the port it says it serves, and plain HTTP/1.1 GETs
// written byte for byte (a client library would normalise the traversals the tests mean to send).

#include <arpa/inet.h>
#include <fcntl.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "test_support.hpp"

namespace autotelic::testing_support {

/// A fresh folder for this process's files: TempDir/PREFIX-PID, emptied.
inline std::filesystem::path fresh_dir(const std::string& prefix) {
  const std::filesystem::path p =
      std::filesystem::path(testing::TempDir()) / (prefix + "-" + std::to_string(getpid()));
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  return p;
}

/// `autotelic ARGS...` running in the background, its stderr (and stdout) in `log`.
struct Served {
  pid_t pid = -1;
  std::filesystem::path log;
  int port = 0;  ///< from "serving ... at http://HOST:PORT/" (0 until it said so)
};

/// Starts `autotelic` with `args`; waits up to 30 s for it to say its port (it may exit first: port 0).
inline Served start_autotelic(const std::vector<std::string>& args, const std::filesystem::path& log) {
  Served s;
  s.log = log;
  s.pid = fork();
  if (s.pid == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fd, 1);
    dup2(fd, 2);
    std::vector<char*> argv{const_cast<char*>(AUTOTELIC_BIN)};
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(AUTOTELIC_BIN, argv.data());
    _exit(127);
  }
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (std::chrono::steady_clock::now() < until) {
    const std::string text = slurp(log);
    const std::size_t at = text.find("http://");
    const std::size_t colon = at == std::string::npos ? at : text.find(':', at + 7);
    if (colon != std::string::npos && text.find("/ (", colon) != std::string::npos) {
      s.port = std::stoi(text.substr(colon + 1));
      break;
    }
    if (waitpid(s.pid, nullptr, WNOHANG) == s.pid) {  // gone without serving
      s.pid = -1;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return s;
}

/// Waits up to `most` for the process to exit; its exit code, 128 + N for signal N, or -1 on timeout.
inline int wait_exit(Served& s, std::chrono::seconds most = std::chrono::seconds(60)) {
  const auto until = std::chrono::steady_clock::now() + most;
  int status = 0;
  while (std::chrono::steady_clock::now() < until) {
    if (waitpid(s.pid, &status, WNOHANG) == s.pid) {
      s.pid = -1;
      return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return -1;
}

/// A connected TCP socket to 127.0.0.1:`port`, or -1.
inline int connect_local(int port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
    ::close(fd);
    return -1;
  }
  return fd;
}

/// An answer: its status (0: none came) and body.
struct Reply {
  int status = 0;
  std::string body;
};

/// Sends `request` as it is and reads the whole answer (the server closes: Connection: close).
inline Reply send_raw(int port, const std::string& request) {
  Reply r;
  const int fd = connect_local(port);
  if (fd < 0) return r;
  timeval tv{10, 0};
  setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  ::send(fd, request.data(), request.size(), MSG_NOSIGNAL);
  std::string text;
  char buf[8192];
  for (ssize_t n; (n = ::recv(fd, buf, sizeof buf, 0)) > 0;) text.append(buf, static_cast<std::size_t>(n));
  ::close(fd);
  if (text.rfind("HTTP/1.", 0) == 0 && text.size() > 12) r.status = std::atoi(text.c_str() + 9);
  const std::size_t body = text.find("\r\n\r\n");
  if (body != std::string::npos) r.body = text.substr(body + 4);
  return r;
}

/// GET `target` (sent byte for byte) from 127.0.0.1:`port`.
inline Reply get(int port, const std::string& target) {
  return send_raw(port, "GET " + target + " HTTP/1.1\r\nHost: 127.0.0.1:" + std::to_string(port) +
                            "\r\nConnection: close\r\n\r\n");
}

/// Every file under `dir` (relative names, sorted) and its bytes.
inline std::vector<std::pair<std::string, std::string>> folder_bytes(const std::filesystem::path& dir) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir)) {
    if (e.is_regular_file()) out.emplace_back(e.path().lexically_relative(dir).string(), slurp(e.path()));
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace autotelic::testing_support
