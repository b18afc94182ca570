// Fly settings and their keys.
#include "engine/fly/FlySettings.h"

#include <cstdlib>
#include <string>

#include <GLFW/glfw3.h>

namespace tessera::fly {
namespace {

template <class E>
E next(E value, int count) {
    return static_cast<E>((static_cast<int>(value) + 1) % count);
}

}  // namespace

render::TerrainSettings FlySettings::applyTo(render::TerrainSettings s) const {
    // Imagery comes with the scene's data, not a toggle: the frame keeps it.
    s.key = {shading, spacing, policy, effects | render::kEffectLevelCapture | (s.key.effects & render::kEffectImagery)};
    s.params = params;
    s.knob = knobs[static_cast<std::size_t>(policy)];
    s.triangleBudget = triangleBudget;
    s.wireframeOverlay = wireframe;
    return s;
}

std::string_view keyHelp() {
    return "W/A/S/D      fly forward, left, back, right\n"
           "Q/E          down, up\n"
           "Shift        four times faster\n"
           "wheel        change speed\n"
           "right mouse  hold and move to look around\n"
           "F1           show or hide this help\n"
           "F2           next shading model (Phong, Gouraud, Gooch)\n"
           "F3           next spacing mode\n"
           "F4           wireframe overlay\n"
           "F5           LOD colouring (each patch tinted by its level)\n"
           "F6           next LOD policy\n"
           "F7 / F8 / F9 materials / contour lines / fog\n"
           "F10          culling\n"
           "F11          illustration edges (silhouettes and creases)\n"
           "P            particles (the scene's [particles], else snow)\n"
           "+ / -        raise / lower the policy's knob\n"
           "] / [        triangle budget: on at a million, doubled / halved, off below a thousand\n"
           "F12          save a screenshot PNG\n"
           "Esc          quit\n";
}

bool applyKey(FlySettings& s, int key) {
    switch (key) {
        case GLFW_KEY_F1: s.showHelp = !s.showHelp; return true;
        case GLFW_KEY_F2: s.shading = next(s.shading, render::kShadingCount); return true;
        case GLFW_KEY_F3: s.spacing = next(s.spacing, terrain::kSpacingCount); return true;
        case GLFW_KEY_F4: s.wireframe = !s.wireframe; return true;
        case GLFW_KEY_F5: s.effects ^= render::kEffectLodColour; return true;
        case GLFW_KEY_F7: s.effects ^= render::kEffectMaterials; return true;
        case GLFW_KEY_F8: s.effects ^= render::kEffectContours; return true;
        case GLFW_KEY_F9: s.effects ^= render::kEffectFog; return true;
        case GLFW_KEY_F10: s.effects ^= render::kEffectCulling; return true;
        case GLFW_KEY_F11: s.effects ^= render::kEffectEdges; return true;
        case GLFW_KEY_P: s.effects ^= render::kEffectParticles; return true;
        case GLFW_KEY_F6: s.policy = next(s.policy, terrain::kLodPolicyCount); return true;
        case GLFW_KEY_EQUAL:
        case GLFW_KEY_KP_ADD: s.knob() = terrain::knobRange(s.policy).clamp(s.knob() * 1.25f); return true;
        case GLFW_KEY_MINUS:
        case GLFW_KEY_KP_SUBTRACT: s.knob() = terrain::knobRange(s.policy).clamp(s.knob() / 1.25f); return true;
        // A budget of a million triangles to start from; then halved or doubled, and off below 1000.
        case GLFW_KEY_RIGHT_BRACKET: s.triangleBudget = s.triangleBudget > 0 ? s.triangleBudget * 2 : 1000000; return true;
        case GLFW_KEY_LEFT_BRACKET: s.triangleBudget = s.triangleBudget / 2 >= 1000 ? s.triangleBudget / 2 : 0; return true;
        case GLFW_KEY_F12: s.screenshot = true; return true;
        default: return false;
    }
}

std::optional<int> keyCode(std::string_view name) {
    if (name.size() >= 2 && name[0] == 'F') {
        const int n = std::atoi(std::string(name.substr(1)).c_str());
        if (n >= 1 && n <= 12) return GLFW_KEY_F1 + n - 1;
    }
    if (name.size() == 1 && name[0] >= 'A' && name[0] <= 'Z') return GLFW_KEY_A + (name[0] - 'A');
    if (name == "EQUAL" || name == "PLUS") return GLFW_KEY_EQUAL;
    if (name == "MINUS") return GLFW_KEY_MINUS;
    if (name == "LEFT_BRACKET") return GLFW_KEY_LEFT_BRACKET;
    if (name == "RIGHT_BRACKET") return GLFW_KEY_RIGHT_BRACKET;
    return std::nullopt;
}

}  // namespace tessera::fly
