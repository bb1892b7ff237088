#pragma once
// Checkpoints as older builds wrote them, made from this build's (io/checkpoint.hpp's layout): format 7 (a
// hash of the config in place of its key values) and format 8 without some keys (a build before them); and
// config.toml without a key's line. The tests of resuming old folders read these.

#include <cstring>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "autotelic/core/bytes.hpp"
#include "autotelic/core/rng.hpp"
#include "autotelic/experiment/config.hpp"
#include "autotelic/experiment/step.hpp"
#include "autotelic/learn/network_codec.hpp"

namespace autotelic::testing_support {

/// Where format 8's key values lie in `bytes` (a checkpoint of `state`): after the magic number (8 bytes),
/// the version (4) and the banks; {offset, length}.
inline std::pair<std::size_t, std::size_t> key_values_block(const std::string& bytes,
                                                            const experiment::RunState& state) {
  core::ByteWriter banks;
  learn::put_banks(banks, state.world.layout);
  const std::size_t at = 12 + banks.size();
  core::ByteReader in(bytes, at);
  std::uint32_t count = 0;
  in.get(count);
  std::string_view key, value;
  for (std::uint32_t i = 0; i < count; ++i) {
    in.get_bytes(key, bytes.size());
    in.get_bytes(value, bytes.size());
  }
  return {at, in.pos() - at};
}

/// `bytes` with its key values replaced by `block`, its version by `version` and its checksum made anew.
inline std::string with_tie(const std::string& bytes, const experiment::RunState& state,
                            std::string_view block, std::uint32_t version) {
  const auto [at, length] = key_values_block(bytes, state);
  std::string body = bytes.substr(0, bytes.size() - sizeof(std::uint64_t));
  std::memcpy(body.data() + 8, &version, sizeof version);
  body.replace(at, length, block);
  const std::uint64_t sum = core::checksum64(body);
  body.append(reinterpret_cast<const char*>(&sum), sizeof sum);
  return body;
}

/// Format 7's bytes of a format 8 checkpoint of `state`: the u64 `hash` of the config in place of its key
/// values.
inline std::string as_format7(const std::string& bytes, const experiment::RunState& state,
                              std::uint64_t hash) {
  std::string block(sizeof hash, '\0');
  std::memcpy(block.data(), &hash, sizeof hash);
  return with_tie(bytes, state, block, 7);
}

/// A format 8 checkpoint of `state` whose key values are `values` (as a build with other keys wrote them).
inline std::string with_key_values(const std::string& bytes, const experiment::RunState& state,
                                   const std::vector<std::pair<std::string, std::string>>& values) {
  core::ByteWriter block;
  block.put<std::uint32_t>(static_cast<std::uint32_t>(values.size()));
  for (const auto& [key, value] : values) {
    block.put_bytes(key);
    block.put_bytes(value);
  }
  return with_tie(bytes, state, block.bytes(), 8);
}

/// experiment::key_values of `config` without `key`.
inline std::vector<std::pair<std::string, std::string>> key_values_without(const experiment::Config& config,
                                                                           const std::string& key) {
  std::vector<std::pair<std::string, std::string>> out;
  for (auto& kv : experiment::key_values(config)) {
    if (kv.first != key) out.push_back(std::move(kv));
  }
  return out;
}

/// Every key name of experiment::key_values of `config` but `key`.
inline std::vector<std::string> key_names_without(const experiment::Config& config, const std::string& key) {
  std::vector<std::string> out;
  for (auto& kv : key_values_without(config, key)) out.push_back(std::move(kv.first));
  return out;
}

/// config.toml's `text` without the line of `key` ("table.name", a table's own key).
inline std::string without_key_line(const std::string& text, const std::string& key) {
  const std::string table = "[" + key.substr(0, key.find('.')) + "]";
  const std::string name = key.substr(key.find('.') + 1) + " = ";
  std::istringstream in(text);
  std::string out, line, current;
  while (std::getline(in, line)) {
    if (!line.empty() && line[0] == '[') current = line;
    if (current == table && line.rfind(name, 0) == 0) continue;
    out += line + "\n";
  }
  return out;
}

}  // namespace autotelic::testing_support
