#pragma once
// A config choice: an enum class whose values have names. Each such enum declares, beside itself, its names
// as `inline constexpr core::Named<E> kNAMES[]` and a function `choices(E)` returning them (found by
// argument-dependent lookup), so that the config parses, prints and lists every choice key the same way.

#include <span>
#include <string>
#include <string_view>

namespace autotelic::core {

/// One value of a choice and its name in configs.
template <class E>
struct Named {
  E value;
  std::string_view name;
};

/// The name of `value` among `names` ("" if it has none).
template <class E>
constexpr std::string_view name_of(std::span<const Named<E>> names, E value) {
  for (const Named<E>& n : names) {
    if (n.value == value) return n.name;
  }
  return "";
}

/// Sets `out` to the value named `name`; false (out untouched) when no value has that name.
template <class E>
constexpr bool parse_named(std::span<const Named<E>> names, std::string_view name, E& out) {
  for (const Named<E>& n : names) {
    if (n.name == name) {
      out = n.value;
      return true;
    }
  }
  return false;
}

/// The names, comma separated ("keep, hidden"), for messages and `autotelic keys`.
template <class E>
std::string names_of(std::span<const Named<E>> names) {
  std::string s;
  for (const Named<E>& n : names) s += (s.empty() ? "" : ", ") + std::string(n.name);
  return s;
}

}  // namespace autotelic::core
