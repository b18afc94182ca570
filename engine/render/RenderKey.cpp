// Render key names, bits and defines.
#include "engine/render/RenderKey.h"

namespace tessera::render {
namespace {

constexpr Shading kShadings[] = {Shading::Phong, Shading::Gouraud, Shading::Gooch};
constexpr terrain::Spacing kSpacings[] = {terrain::Spacing::Equal, terrain::Spacing::FractionalEven,
                                          terrain::Spacing::FractionalOdd};
constexpr terrain::LodPolicy kPolicies[] = {terrain::LodPolicy::Uniform, terrain::LodPolicy::Distance,
                                            terrain::LodPolicy::EdgePixels, terrain::LodPolicy::ErrorBounded};

struct EffectInfo {
    Effect bit;
    const char* define;
    const char* suffix;
};
constexpr EffectInfo kEffects[] = {
    {kEffectLevelCapture, "EFFECT_LEVEL_CAPTURE", "levels"},
    {kEffectCulling, "EFFECT_CULLING", "cull"},
    {kEffectWorldPosition, "EFFECT_WORLD_POSITION", "world"},
    {kEffectLodColour, "EFFECT_LOD_COLOUR", "lodcolour"},
    {kEffectWireframe, "EFFECT_WIREFRAME", "wireframe"},
    {kEffectVertexCapture, "EFFECT_VERTEX_CAPTURE", "vertices"},
    {kEffectEdgeNudge, "EFFECT_EDGE_NUDGE", "nudge"},
};

std::string upper(std::string_view s) {
    std::string out;
    for (char c : s) out += c == '-' ? '_' : static_cast<char>(c >= 'a' && c <= 'z' ? c - 32 : c);
    return out;
}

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
    return static_cast<std::uint32_t>(shading) | static_cast<std::uint32_t>(spacing) << 2 |
           static_cast<std::uint32_t>(policy) << 4 | effects << 6;
}

std::string RenderKey::name() const {
    std::string n = std::string(shadingName(shading)) + "/" + std::string(terrain::spacingName(spacing)) + "/" +
                    std::string(terrain::lodPolicyName(policy));
    for (const EffectInfo& e : kEffects)
        if (effects & e.bit) n += std::string("+") + e.suffix;
    return n;
}

std::vector<std::string> RenderKey::defines() const {
    std::vector<std::string> d;
    if (!(effects & kEffectWireframe)) d.push_back("SHADING_" + upper(shadingName(shading)));
    d.push_back("SPACING " + std::string(terrain::spacingName(spacing)) + "_spacing");
    d.push_back("LOD_" + upper(terrain::lodPolicyName(policy)));
    for (const EffectInfo& e : kEffects)
        if (effects & e.bit) d.emplace_back(e.define);
    return d;
}

RenderKey RenderKey::wireframeOverlay() const {
    return {Shading::Phong, spacing, policy, kEffectWireframe | (effects & kEffectCulling)};
}

std::vector<RenderKey> RenderKey::all() {
    std::vector<RenderKey> keys;
    for (terrain::Spacing sp : kSpacings)
        for (terrain::LodPolicy p : kPolicies) {
            for (Shading s : kShadings)
                for (std::uint32_t e = 0; e < kEffectWireframe; ++e) keys.push_back({s, sp, p, e});
            for (std::uint32_t cull : {0u, std::uint32_t(kEffectCulling)})
                keys.push_back({Shading::Phong, sp, p, kEffectWireframe | cull});
            keys.push_back({Shading::Phong, sp, p, kEffectVertexCapture | kEffectLevelCapture});
            for (std::uint32_t cull : {0u, std::uint32_t(kEffectCulling)})
                keys.push_back({Shading::Phong, sp, p, kEffectEdgeNudge | cull});
        }
    return keys;
}

}  // namespace tessera::render
