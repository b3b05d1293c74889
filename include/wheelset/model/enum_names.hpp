#pragma once
// The names of an enum's values as they appear in files and on the command line, from one
// table per enum. An enum opts in with a constexpr function `enum_names(E)`, declared in
// the enum's namespace (found by argument-dependent lookup), that returns an array of
// {value, name}:
//   inline constexpr EnumName<Method> method_names[] = {{Method::Euler, "euler"}, ...};
//   constexpr std::span<const EnumName<Method>> enum_names(Method) noexcept { return method_names; }
// It then has to_string(E) and parse<E>(text) here. In the lowest layer (model), so that the
// enums of every layer, the model's own contact settings included, can use it.

#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>

namespace wheelset {

template <class E>
struct EnumName {
  E value;
  const char* name;
};

template <class E>
concept NamedEnum = std::is_enum_v<E> && requires(E e) {
  { enum_names(e) } -> std::convertible_to<std::span<const EnumName<E>>>;
};

// The name of e in its table; "?" for a value the table lacks.
template <NamedEnum E>
constexpr const char* to_string(E e) noexcept {
  for (const EnumName<E>& n : enum_names(E{}))
    if (n.value == e) return n.name;
  return "?";
}

// The value named `text`; nullopt for a name the table lacks.
template <NamedEnum E>
constexpr std::optional<E> parse(std::string_view text) noexcept {
  for (const EnumName<E>& n : enum_names(E{}))
    if (text == n.name) return n.value;
  return std::nullopt;
}

// The same into `out` (unchanged for an unknown name): false for an unknown name.
template <NamedEnum E>
constexpr bool parse(std::string_view text, E& out) noexcept {
  const std::optional<E> e = parse<E>(text);
  if (e) out = *e;
  return e.has_value();
}

// Every name of the table, ", "-separated, in table order (for messages).
template <NamedEnum E>
std::string name_list() {
  std::string s;
  for (const EnumName<E>& n : enum_names(E{})) s += (s.empty() ? "" : ", ") + std::string(n.name);
  return s;
}

// The value named `text`, or std::invalid_argument "unknown WHAT 'text' (name, name, ...)".
template <NamedEnum E>
E parse_or_throw(std::string_view text, std::string_view what) {
  if (const std::optional<E> e = parse<E>(text)) return *e;
  throw std::invalid_argument("unknown " + std::string(what) + " '" + std::string(text) + "' (" + name_list<E>() + ")");
}

}  // namespace wheelset
