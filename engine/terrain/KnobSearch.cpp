// Bisection for the headline knob.
#include "engine/terrain/KnobSearch.h"

#include <cmath>

namespace tessera::terrain {

SearchResult searchCheapestKnob(const std::function<Probe(float)>& evaluate, Probe meets, Probe misses, bool integer,
                                double tolerance, int maxEvaluations) {
    SearchResult r{meets, misses, 0};
    while (r.evaluations < maxEvaluations && r.best.triangles > r.missed->triangles * (1.0 + tolerance)) {
        const float a = r.missed->knob, b = r.best.knob;
        float mid = std::sqrt(a * b);
        if (integer) {
            mid = std::round(mid);
            if (std::fabs(b - a) <= 1.0f) break;  // adjacent levels: nothing between them
            if (mid == a || mid == b) mid = a + (b > a ? 1.0f : -1.0f);
        } else if (std::fabs(b - a) <= 1e-4f * std::max(a, b)) {
            break;
        }
        const Probe p = evaluate(mid);
        ++r.evaluations;
        if (p.meets && p.triangles <= r.best.triangles) {
            r.best = p;
        } else if (!p.meets) {
            r.missed = p;
        } else {
            // Met the target but cost more than the best so far: triangles are not monotone
            // here, so there is no bracket left to trust.
            break;
        }
    }
    if (r.missed && r.missed->triangles >= r.best.triangles) r.missed.reset();
    return r;
}

}  // namespace tessera::terrain
