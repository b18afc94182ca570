// Render key names, bits and per-stage defines, from the registries.
#include "engine/render/RenderKey.h"

#include <array>
#include <span>

namespace tessera::render {
namespace {

constexpr std::string_view kShadingNames[] = {TESSERA_SHADINGS(TESSERA_REGISTRY_NAME)};
constexpr unsigned kShadingStages[] = {TESSERA_SHADINGS(TESSERA_REGISTRY_THIRD)};
// The tessellator's spacing is a layout qualifier of the evaluation stage; the policy is the
// control stage's.
constexpr unsigned kSpacingStages = kTessEvaluation, kPolicyStages = kTessControl;

constexpr auto kPublicEffectNames = [] {
    std::array<std::string_view, kEffectCount> names{};
    std::size_t n = 0;
    for (const EffectInfo& e : kEffects)
        if (e.isPublic) names[n++] = e.name;
    return std::pair{names, n};
}();

std::span<const std::string_view> publicNames() { return {kPublicEffectNames.first.data(), kPublicEffectNames.second}; }

std::string upper(std::string_view s) {
    std::string out;
    for (char c : s) out += c == '-' ? '_' : static_cast<char>(c >= 'a' && c <= 'z' ? c - 32 : c);
    return out;
}

}  // namespace

std::string_view shadingName(Shading shading) { return kShadingNames[static_cast<std::size_t>(shading)]; }
std::optional<Shading> parseShading(std::string_view name) { return core::parseNamed<Shading>(kShadingNames, name); }
std::string shadingNames() { return core::nameList(kShadingNames); }

std::optional<Effect> parsePublicEffect(std::string_view name) {
    for (const EffectInfo& e : kEffects)
        if (e.isPublic && e.name == name) return e.bit;
    return std::nullopt;
}

std::string publicEffectNames() { return core::nameList(publicNames()); }

std::uint32_t RenderKey::bits() const {
    return static_cast<std::uint32_t>(shading) | static_cast<std::uint32_t>(spacing) << 2 |
           static_cast<std::uint32_t>(policy) << 4 | effects << 6;
}

std::string RenderKey::name() const {
    std::string n = std::string(shadingName(shading)) + "/" + std::string(terrain::spacingName(spacing)) + "/" +
                    std::string(terrain::lodPolicyName(policy));
    for (const EffectInfo& e : kEffects)
        if (effects & e.bit) n += "+" + std::string(e.name);
    return n;
}

std::vector<std::string> RenderKey::defines(gl::Stage stage) const { return definesIn(stageBit(stage)); }

std::vector<std::string> RenderKey::defines() const { return definesIn(~0u); }

std::vector<std::string> RenderKey::definesIn(unsigned stages) const {
    std::vector<std::string> d;
    if (!(effects & kEffectWireframe) && (kShadingStages[static_cast<std::size_t>(shading)] & stages))
        d.push_back("SHADING_" + upper(shadingName(shading)));
    if (kSpacingStages & stages) d.push_back("SPACING " + std::string(terrain::spacingName(spacing)) + "_spacing");
    // Given levels take the place of the policy's and the culling's in the control stage.
    const unsigned lodStages = effects & kEffectGivenLevels ? 0u : kTessControl;
    if (kPolicyStages & lodStages & stages) d.push_back("LOD_" + upper(terrain::lodPolicyName(policy)));
    for (const EffectInfo& e : kEffects)
        if ((effects & e.bit) && (e.stages & stages) && (e.bit != kEffectCulling || (lodStages & stages))) d.emplace_back(e.define);
    return d;
}

std::vector<std::string> RenderKey::shadedDefines(std::uint32_t reached) const {
    std::vector<std::string> d{"SHADING_" + upper(shadingName(shading))};
    for (const EffectInfo& e : kEffects)
        if (effects & reached & e.bit) d.emplace_back(e.define);
    return d;
}

RenderKey RenderKey::wireframeOverlay() const {
    return {Shading::Phong, spacing, policy, kEffectWireframe | (effects & (kEffectCulling | kEffectHeightTiles | kEffectHeightPyramid | kEffectHeightResident | kEffectGivenLevels))};
}

std::vector<RenderKey> RenderKey::all() {
    std::vector<RenderKey> keys;
    for (terrain::Spacing sp : terrain::kSpacings)
        for (terrain::LodPolicy p : terrain::kLodPolicies) {
            for (Shading s : kShadings)
                for (std::uint32_t e = 0; e < kEffectWireframe; ++e) keys.push_back({s, sp, p, e});
            for (std::uint32_t cull : {0u, std::uint32_t(kEffectCulling)})
                keys.push_back({Shading::Phong, sp, p, kEffectWireframe | cull});
            keys.push_back({Shading::Phong, sp, p, kEffectHeightTiles | kEffectCulling});
            keys.push_back({Shading::Phong, sp, p, kEffectWireframe | kEffectHeightTiles});
            keys.push_back({Shading::Phong, sp, p, kEffectVertexCapture | kEffectLevelCapture});
            keys.push_back({Shading::Phong, sp, p, kEffectGivenLevels | kEffectCulling | kEffectLevelCapture});
            keys.push_back({Shading::Phong, sp, p, kEffectGivenLevels | kEffectLodColour});
            keys.push_back({Shading::Phong, sp, p, kEffectWireframe | kEffectGivenLevels | kEffectCulling});
            for (std::uint32_t cull : {0u, std::uint32_t(kEffectCulling)})
                keys.push_back({Shading::Phong, sp, p, kEffectEdgeNudge | cull});
            if (sp != terrain::Spacing::FractionalOdd) continue;
            constexpr std::uint32_t kSurface = kEffectMaterials | kEffectContours | kEffectFog | kEffectEdges;
            for (Shading s : kShadings)
                for (std::uint32_t e : {std::uint32_t(kEffectMaterials), std::uint32_t(kEffectContours), std::uint32_t(kEffectFog),
                                        std::uint32_t(kEffectEdges), kSurface | kEffectLodColour | kEffectCulling,
                                        std::uint32_t(kEffectImagery), kEffectImagery | kEffectWorldPosition | kEffectFog})
                    keys.push_back({s, sp, p, e});
        }
    return keys;
}

}  // namespace tessera::render
