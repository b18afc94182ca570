// Registry name lookup and choice lists.
#include "engine/core/Names.h"

namespace tessera::core {

std::optional<std::size_t> findName(std::span<const std::string_view> names, std::string_view name) {
    for (std::size_t i = 0; i < names.size(); ++i)
        if (names[i] == name) return i;
    return std::nullopt;
}

std::string nameList(std::span<const std::string_view> names) {
    std::string s;
    for (std::size_t i = 0; i < names.size(); ++i)
        s += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + std::string(names[i]);
    return s;
}

}  // namespace tessera::core
