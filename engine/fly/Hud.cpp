// HUD drawing with Dear ImGui and its GLFW / OpenGL 3 backends (from Debian's libimgui-dev).
#include "engine/fly/Hud.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

namespace tessera::fly {
namespace {

template <class E, class Name>
void combo(const char* label, E& value, int count, Name name) {
    if (ImGui::BeginCombo(label, std::string(name(value)).c_str())) {
        for (int i = 0; i < count; ++i) {
            const E e = static_cast<E>(i);
            if (ImGui::Selectable(std::string(name(e)).c_str(), e == value)) value = e;
        }
        ImGui::EndCombo();
    }
}

}  // namespace

Hud::Hud(GLFWwindow* window) {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini beside the user's files
    ImGui::StyleColorsDark();
    ImGui_ImplGlfw_InitForOpenGL(window, true);
    ImGui_ImplOpenGL3_Init("#version 450");
}

Hud::~Hud() {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
}

bool Hud::wantsMouse() const { return ImGui::GetIO().WantCaptureMouse; }

void Hud::draw(const HudStats& s, FlySettings& settings) {
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    ImGui::SetNextWindowPos({10, 10}, ImGuiCond_FirstUseEver);
    ImGui::Begin("Tessera", nullptr, ImGuiWindowFlags_AlwaysAutoResize);
    ImGui::Text("frame  CPU %.2f ms   GPU %.2f ms", s.cpuMs, s.gpuMs);
    ImGui::Text("triangles %lld", s.triangles);
    ImGui::Text("patches drawn %d   culled %d", s.patches - s.culled, s.culled);
    ImGui::Text("camera %.0f, %.0f, %.0f m", s.position.x, s.position.y, s.position.z);
    ImGui::Text("altitude %.1f m above ground   speed %.0f m/s", s.altitude, s.speed);
    ImGui::Separator();
    combo("LOD policy", settings.policy, terrain::kLodPolicyCount, terrain::lodPolicyName);
    const std::string knob(terrain::lodKnobName(settings.policy));
    const terrain::KnobRange& range = terrain::knobRange(settings.policy);
    ImGui::SliderFloat(knob.c_str(), &settings.knob(), range.least, range.most, "%.3g", ImGuiSliderFlags_Logarithmic);
    // The budget, in thousands of triangles (0: none), and what held the frame.
    int thousands = int(std::min<std::int64_t>(settings.triangleBudget / 1000, 1 << 30));
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 8.0f);  // as narrow as the HUD was without it
    if (ImGui::InputInt("budget (k tris)", &thousands, 100, 1000)) settings.triangleBudget = std::int64_t(std::max(thousands, 0)) * 1000;
    if (settings.policy == terrain::LodPolicy::ErrorBounded) ImGui::Text("error bound %.3g px, set by the %s", s.knob, std::string(terrain::bindingName(s.binding)).c_str());
    else ImGui::Text("%s %.3g, set by the %s", knob.c_str(), s.knob, std::string(terrain::bindingName(s.binding)).c_str());
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 8.0f);
    float frameBudget = float(settings.frameBudgetMs);
    if (ImGui::InputFloat("frame budget (ms)", &frameBudget, 5.0f, 50.0f, "%.0f")) settings.frameBudgetMs = std::max(0.0f, frameBudget);
    if (settings.frameBudgetMs > 0.0) ImGui::Text("frame %.1f ms of %.0f: %lld triangles allowed", s.frameMs, settings.frameBudgetMs, s.triangleBudget);
    if (s.triangleBudget > 0) ImGui::Text("budget search %d frames predicted, %.2f ms", s.budgetProbes, s.budgetMs);
    if (s.streamTiles > 0) ImGui::Text("streamed tiles %d of %d", s.streamArrived, s.streamTiles);
    combo("spacing", settings.spacing, terrain::kSpacingCount, terrain::spacingName);
    combo("shading", settings.shading, render::kShadingCount, render::shadingName);
    // Every effect a scene can name; the frame's plan follows the next draw.
    for (const render::EffectInfo& e : render::kEffects) {
        if (!e.isPublic) continue;
        const std::string name(e.name);
        if (e.bit == render::kEffectWireframe) ImGui::Checkbox(name.c_str(), &settings.wireframe);
        else ImGui::CheckboxFlags(name.c_str(), &settings.effects, e.bit);
    }
    ImGui::TextDisabled("F1: keys");
    ImGui::End();
    if (settings.showHelp) {
        ImGui::SetNextWindowPos({10, 300}, ImGuiCond_FirstUseEver);
        ImGui::Begin("Keys", &settings.showHelp, ImGuiWindowFlags_AlwaysAutoResize);
        ImGui::TextUnformatted(keyHelp().data(), keyHelp().data() + keyHelp().size());
        ImGui::End();
    }
    ImGui::Render();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

}  // namespace tessera::fly
