// The names of a registry (an X-macro's name column): lookup, and the choice list that help texts
// and error messages print, so no list of names is copied by hand.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace tessera::core {

/// The index of `name` among `names`.
std::optional<std::size_t> findName(std::span<const std::string_view> names, std::string_view name);
/// "a, b or c".
std::string nameList(std::span<const std::string_view> names);

/// An enum's value named `name`, its enumerators being 0..N-1 in the order of `names`.
template <class Enum>
std::optional<Enum> parseNamed(std::span<const std::string_view> names, std::string_view name) {
    const auto i = findName(names, name);
    if (!i) return std::nullopt;
    return static_cast<Enum>(*i);
}

}  // namespace tessera::core
