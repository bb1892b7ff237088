#pragma once
// Which file of a served folder a request names, if any. The page's server (view/serve.hpp) answers a
// request under /files/ only with a regular file inside the folder it serves, read only; everything else is
// a 404: `..` and `.` segments, names starting with a dot, empty segments and absolute paths, backslashes,
// control characters, a `%` left after the one percent-decoding (a double-encoded traversal such as
// %252e%252e), malformed escapes, and any path whose real location (symlinks followed) is outside the folder.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace autotelic::view {

/// Decodes %XX escapes once. nullopt for a malformed escape (a % not followed by two hex digits).
std::optional<std::string> percent_decode(std::string_view text);

/// The regular file that `relative` (the request's path after /files/, still percent-encoded, no query)
/// names inside `root` (the served folder, canonical: std::filesystem::canonical), or nullopt when it is
/// refused as above or is not a regular file.
std::optional<std::filesystem::path> served_file(const std::filesystem::path& root,
                                                 std::string_view relative);

}  // namespace autotelic::view
