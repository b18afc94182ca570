// The triangle budget: the finest knob of a policy whose frame takes at most N triangles by the
// exact prediction (PrimitiveCount.h over the CPU twin's levels), which the control shader is then
// handed (render::kEffectGivenLevels), so that the GPU generates exactly what was predicted.
// The search is bracketing and bisection in the knob, warm-started from the last frame's: on a
// steady flight the last knob and one step finer bracket the budget already.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

#include "engine/core/Names.h"
#include "engine/terrain/LodPolicy.h"

namespace tessera::terrain {

// X(enumerator, name, meaning): what set a frame's knob, for --stats, the HUD and the benchmark.
#define TESSERA_BINDINGS(X)                                                                       \
    X(Knob, "knob", "the knob's own frame fits the budget (or there is none)")                    \
    X(Budget, "budget", "the knob was coarsened until the frame fitted the budget")               \
    X(Floor, "floor", "even the coarsest knob's frame exceeds the budget: that frame is drawn")

enum class Binding { TESSERA_BINDINGS(TESSERA_REGISTRY_ENUMERATOR) };
std::string_view bindingName(Binding binding);

struct BudgetFit {
    float knob = 0.0f;            // the knob the frame is drawn at
    std::int64_t triangles = 0;   // its predicted triangles
    Binding binding = Binding::Knob;
    int probes = 0;               // frames predicted by the search
};

/// The finest knob no finer than `knob` whose frame's triangles, `count(knob)`, are at most
/// `budget` (> 0), within `tolerance` (relative, in triangles) of the dearest frame over it.
/// warm: the last frame's knob, where the search starts. integer: whole knobs only (uniform
/// levels under equal spacing). A frame over the budget is never returned but as Binding::Floor.
BudgetFit fitTriangleBudget(LodPolicy policy, float knob, std::optional<float> warm, std::int64_t budget, bool integer,
                            const std::function<std::int64_t(float)>& count, double tolerance = 0.02);

}  // namespace tessera::terrain
