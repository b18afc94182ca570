// Terrain for GL tests: real elevation data where ../shared has it, else the shipped map.
#pragma once

#include <string>

#include "engine/terrain/Heightmap.h"

namespace tessera::test {

struct TestTerrain {
    terrain::Heightmap map;
    std::string name;
};

/// heightmaps/hills_257.png at its documented scale (0.02 m per unit, 30 m texels).
terrain::Heightmap shippedHills();
/// The same map on texels 30 m east by 45 m south, as a geographic grid away from the equator has.
terrain::Heightmap shippedHillsNonSquare();
/// A 257 x 257 window of Puget Sound around Mt Rainier (small enough for llvmpipe's
/// full-resolution reference frames) when ../shared has it, else the shipped hills. A shared file
/// that exists but fails to load adds a test failure.
TestTerrain realOrShipped();

}  // namespace tessera::test
