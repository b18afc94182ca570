// Popping: how far the surface jumps on screen from one frame to the next because the levels
// changed, with the camera's own motion taken out.
#pragma once

#include "engine/bench/Benchmark.h"

namespace tessera::bench {

/// Along `steps` frames of the flight, each 1/600 of its duration apart (a slow flight), draws
/// frame t's view twice, with frame t-1's levels and with its own, and takes per pixel covered
/// in both (and not an artefact) the change of the signed screen-space deviation from the
/// bilinear surface (render::pixelErrors). Uses config.spacing and the given policy and knob.
core::Result<PoppingResult> measurePopping(const terrain::Heightmap& map, const FlightPath& flight,
                                           const BenchConfig& config, const gl::ContextInfo& info,
                                           terrain::LodPolicy policy, float knob, int steps);

}  // namespace tessera::bench
