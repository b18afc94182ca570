// Render key names, bits and defines.
#include "engine/render/RenderKey.h"

namespace tessera::render {
namespace {

constexpr Shading kShadings[] = {Shading::Phong, Shading::Gouraud, Shading::Gooch};
constexpr terrain::Spacing kSpacings[] = {terrain::Spacing::Equal, terrain::Spacing::FractionalEven,
                                          terrain::Spacing::FractionalOdd};
constexpr std::uint32_t kAllEffects = kEffectLevelCapture;

}  // namespace

std::string_view shadingName(Shading shading) {
    switch (shading) {
        case Shading::Phong: return "phong";
        case Shading::Gouraud: return "gouraud";
        case Shading::Gooch: return "gooch";
    }
    return "phong";
}

std::optional<Shading> parseShading(std::string_view name) {
    for (Shading s : kShadings)
        if (shadingName(s) == name) return s;
    return std::nullopt;
}

std::uint32_t RenderKey::bits() const {
    return static_cast<std::uint32_t>(shading) | static_cast<std::uint32_t>(spacing) << 2 | effects << 4;
}

std::string RenderKey::name() const {
    std::string n = std::string(shadingName(shading)) + "/" + std::string(terrain::spacingName(spacing));
    if (effects & kEffectLevelCapture) n += "+levels";
    return n;
}

std::vector<std::string> RenderKey::defines() const {
    std::vector<std::string> d;
    switch (shading) {
        case Shading::Phong: d.emplace_back("SHADING_PHONG"); break;
        case Shading::Gouraud: d.emplace_back("SHADING_GOURAUD"); break;
        case Shading::Gooch: d.emplace_back("SHADING_GOOCH"); break;
    }
    d.push_back("SPACING " + std::string(terrain::spacingName(spacing)) + "_spacing");
    if (effects & kEffectLevelCapture) d.emplace_back("EFFECT_LEVEL_CAPTURE");
    return d;
}

std::vector<RenderKey> RenderKey::all() {
    std::vector<RenderKey> keys;
    for (Shading s : kShadings)
        for (terrain::Spacing sp : kSpacings)
            for (std::uint32_t e = 0; e <= kAllEffects; ++e)
                if ((e & ~kAllEffects) == 0) keys.push_back({s, sp, e});
    return keys;
}

}  // namespace tessera::render
