// Registries: X-macro lists X(enumerator, name, ...), one row per entry. Their first two columns,
// the names' lookup, and the choice list that help texts and error messages print, so no list of
// names is copied by hand.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>

// Expansions of a registry's rows: the enumerator (for the enum), the name (for its names array),
// the column after the name (for a registry's one other array), and one count per row (for the
// number of entries).
#define TESSERA_REGISTRY_ENUMERATOR(e, ...) e,
#define TESSERA_REGISTRY_NAME(e, name, ...) name,
#define TESSERA_REGISTRY_THIRD(e, name, third, ...) third,
#define TESSERA_REGISTRY_COUNT(...) +1

namespace tessera::core {

/// Every value of an enum whose enumerators are 0..N-1, in order.
template <class Enum, int N>
constexpr std::array<Enum, N> enumerators() {
    std::array<Enum, N> values{};
    for (int i = 0; i < N; ++i) values[std::size_t(i)] = static_cast<Enum>(i);
    return values;
}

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
