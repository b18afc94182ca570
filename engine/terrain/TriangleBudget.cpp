// The triangle budget's search.
#include "engine/terrain/TriangleBudget.h"

#include <algorithm>
#include <cmath>

#include "engine/terrain/KnobSearch.h"

namespace tessera::terrain {
namespace {

constexpr std::string_view kBindingNames[] = {TESSERA_BINDINGS(TESSERA_REGISTRY_NAME)};

// The knob `factor` times coarser (finer for a factor below 1), in the range; whole where asked,
// and then at least one whole step on.
float scaled(const KnobRange& r, float k, double factor, bool integer) {
    const bool up = (factor > 1.0) != r.largerIsFiner;  // the knob grows
    float next = float(up == (factor > 1.0) ? k * factor : k / factor);
    if (integer) next = up ? std::max(std::ceil(next), k + 1.0f) : std::min(std::floor(next), k - 1.0f);
    return r.clamp(next);
}

}  // namespace

std::string_view bindingName(Binding binding) { return kBindingNames[static_cast<std::size_t>(binding)]; }

BudgetFit fitTriangleBudget(LodPolicy policy, float knob, std::optional<float> warm, std::int64_t budget, bool integer,
                            const std::function<std::int64_t(float)>& count, double tolerance) {
    const KnobRange& r = knobRange(policy);
    int probes = 0;
    // searchCheapestKnob's terms: a knob "meets" when it is over the budget, so that the cheapest
    // knob over it and the dearest one under it are the bracket it closes.
    const auto probe = [&](float k) {
        ++probes;
        const std::int64_t t = count(k);
        return Probe{k, double(t), t > budget};
    };
    const Probe own = probe(knob);
    if (!own.meets) return {knob, std::int64_t(own.triangles), Binding::Knob, probes};
    Probe over = own;
    std::optional<Probe> under;
    // From the last frame's knob where it is coarser than this one: it fits, most often, and a
    // step finer does not.
    if (warm && r.finer(*warm, knob) == knob && *warm != knob) {
        const Probe w = probe(r.clamp(*warm));
        if (w.meets) {
            over = w;
        } else {
            under = w;
            for (double step = 1.05;; step *= step) {
                const float k = scaled(r, w.knob, 1.0 / step, integer);
                if (r.finer(k, knob) == k || k == under->knob) break;  // as fine as the knob, known to be over
                const Probe p = probe(k);
                if (p.meets) {
                    over = p;
                    break;
                }
                under = p;
            }
        }
    }
    // Coarser until a frame fits: by the square root of the excess (triangles go as the square of
    // a level), at least a tenth.
    while (!under) {
        const float k = scaled(r, over.knob, std::max(1.1, std::sqrt(over.triangles / double(budget))), integer);
        if (k == over.knob) return {k, std::int64_t(over.triangles), Binding::Floor, probes};
        const Probe p = probe(k);
        if (p.meets) over = p;
        else under = p;
    }
    const SearchResult closed = searchCheapestKnob(probe, over, *under, integer, tolerance);
    const Probe& fit = closed.missed ? *closed.missed : *under;
    return {fit.knob, std::int64_t(fit.triangles), Binding::Budget, probes};
}

}  // namespace tessera::terrain
