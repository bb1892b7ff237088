#include "autotelic/view/serve_paths.hpp"

#include <system_error>

namespace autotelic::view {
namespace fs = std::filesystem;
namespace {

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// A segment that may name a file or folder of the served folder: not empty, not a dot name ("." and "..",
// and hidden files such as a run's .starting- folders), no control character.
bool plain_segment(std::string_view seg) {
  if (seg.empty() || seg.front() == '.') return false;
  for (const char c : seg) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) return false;
  }
  return true;
}

// True when `path` is `root` or inside it (both canonical).
bool inside(const fs::path& root, const fs::path& path) {
  auto r = root.begin(), p = path.begin();
  for (; r != root.end(); ++r, ++p) {
    if (p == path.end() || *r != *p) return false;
  }
  return true;
}

}  // namespace

std::optional<std::string> percent_decode(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '%') {
      out += text[i];
      continue;
    }
    if (i + 2 >= text.size()) return std::nullopt;
    const int hi = hex_digit(text[i + 1]), lo = hex_digit(text[i + 2]);
    if (hi < 0 || lo < 0) return std::nullopt;
    out += static_cast<char>(hi * 16 + lo);
    i += 2;
  }
  return out;
}

std::optional<fs::path> served_file(const fs::path& root, std::string_view relative) {
  const std::optional<std::string> decoded = percent_decode(relative);
  if (!decoded || decoded->empty()) return std::nullopt;
  const std::string& rel = *decoded;
  // One decoding only: a % left is a second encoding; a backslash is a separator elsewhere.
  if (rel.find('%') != std::string::npos || rel.find('\\') != std::string::npos) return std::nullopt;
  fs::path path = root;
  std::size_t from = 0;
  while (true) {
    const std::size_t slash = rel.find('/', from);
    const std::string_view seg = std::string_view(rel).substr(from, slash - from);
    if (!plain_segment(seg)) return std::nullopt;  // also a leading / (absolute) and //
    path /= std::string(seg);
    if (slash == std::string::npos) break;
    from = slash + 1;
  }
  std::error_code ec;
  const fs::path real = fs::canonical(path, ec);
  if (ec || !inside(root, real) || !fs::is_regular_file(real, ec)) return std::nullopt;
  return real;
}

}  // namespace autotelic::view
