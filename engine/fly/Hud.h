// The heads-up display (Dear ImGui): live LOD statistics and the controls of FlySettings.
#pragma once

#include "engine/fly/FlySettings.h"

struct GLFWwindow;

namespace tessera::fly {

struct HudStats {
    double cpuMs = 0.0, gpuMs = 0.0;
    long long triangles = 0;
    int patches = 0, culled = 0;
    float knob = 0.0f;  // the knob drawn (under a budget, what it left of the settings')
    terrain::Binding binding = terrain::Binding::Knob;
    int budgetProbes = 0;
    double budgetMs = 0.0;
    double frameMs = 0.0;             // the last frame, input to swap (measured under a budget or --stats)
    long long triangleBudget = 0;     // the frame's, set by the frame-time budget where there is one
    glm::dvec3 position{0.0};
    double altitude = 0.0;
    double speed = 0.0;
    int streamTiles = 0, streamArrived = 0;  // a map streamed by view (terrain::HeightStream); 0: none
};

class Hud {
public:
    /// Installs ImGui over the window (chaining to callbacks set before).
    explicit Hud(GLFWwindow* window);
    Hud(const Hud&) = delete;
    Hud& operator=(const Hud&) = delete;
    ~Hud();

    /// Draws the HUD into the bound framebuffer; controls edit settings.
    void draw(const HudStats& stats, FlySettings& settings);
    /// True while ImGui wants the mouse (then the camera should not look around).
    bool wantsMouse() const;
};

}  // namespace tessera::fly
