#pragma once
// A config choice: an enum class whose values have names. Each such enum declares, beside itself, its names
// as `inline constexpr core::Named<E> kNAMES[]` and a function `choices(E)` returning them (found by
// argument-dependent lookup), so that the config parses, prints and lists every choice key the same way.
// An enum may also declare `choice_noun(E)`, the word its refusal of an unknown name uses.

#include <span>
#include <string>
#include <string_view>
#include <type_traits>

namespace autotelic::core {

/// One value of a choice and its name in configs.
template <class E>
struct Named {
  E value;
  std::string_view name;
};

/// An enum with its names (`choices(E)`): a choice key.
template <class E>
concept Choice = std::is_enum_v<E> && requires(E e) {
  choices(e);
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

/// A config's refusal of `name` for a choice key of type E: "must be one of a, b (got \"name\")", or, for an
/// enum that names what it chooses with `choice_noun(E)` (a body's "shape"), "unknown shape \"name\"
/// (known: a, b)".
template <class E>
std::string unknown_choice(std::string_view name) {
  const std::string names = names_of(choices(E{}));
  if constexpr (requires { choice_noun(E{}); }) {
    return "unknown " + std::string(choice_noun(E{})) + " \"" + std::string(name) + "\" (known: " + names +
           ")";
  } else {
    return "must be one of " + names + " (got \"" + std::string(name) + "\")";
  }
}

}  // namespace autotelic::core
