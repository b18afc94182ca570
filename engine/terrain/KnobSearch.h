// The headline's knob: the cheapest knob of a policy that meets an error target over a flight,
// found by bisection between a knob that misses the target and one that meets it. Triangles are
// monotone in every policy's knob, so the cheapest meeting knob lies between the two; the search
// stops when their triangle counts are within `tolerance` of each other, so the knob it returns
// costs at most that much more than the true cheapest.
#pragma once

#include <functional>
#include <optional>

#include "engine/terrain/LodPolicy.h"

namespace tessera::terrain {

struct Probe {
    float knob = 0.0f;
    double triangles = 0.0;  // mean per frame
    bool meets = false;
};

struct SearchResult {
    Probe best;                   // the cheapest probe that met the target
    std::optional<Probe> missed;  // the most expensive one below it that missed, if any
    int evaluations = 0;          // probes run by the search (not counting the two given)
};

/// `meets` met the target, `misses` (cheaper) did not. Knobs are positive; bisection is
/// geometric (the knobs span decades), and on integers when `integer` (uniform levels, which
/// equal spacing rounds up). Stops at `tolerance` (relative, in triangles) or `maxEvaluations`.
SearchResult searchCheapestKnob(const std::function<Probe(float)>& evaluate, Probe meets, Probe misses, bool integer,
                                double tolerance = 0.02, int maxEvaluations = 10);

/// Whether a search of `policy`'s knob under `spacing` steps by whole knobs: uniform levels under
/// equal spacing, which rounds them up, so nothing lies between two whole ones.
inline bool wholeKnobs(LodPolicy policy, Spacing spacing) { return policy == LodPolicy::Uniform && spacing == Spacing::Equal; }

}  // namespace tessera::terrain
