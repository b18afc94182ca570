// Test terrain loading.
#include "tests/gl/TestTerrain.h"

#include <filesystem>

namespace tessera::test {

terrain::Heightmap shippedHills() {
    return terrain::Heightmap::load(TESSERA_HEIGHTMAPS "/hills_257.png", {0.02, 0.0, 30.0, 16384}).value();
}

TestTerrain realOrShipped() {
    const std::filesystem::path puget = TESSERA_SHARED_HEIGHTMAPS "/puget_sound/ps_height_1k.png";
    if (std::filesystem::exists(puget)) {
        auto map = terrain::Heightmap::load(puget, {0.1, 0.0, 160.0, 16384});
        if (map) return {map.value().crop(672, 400, 257, 257).value(), "puget_sound around Rainier"};
    }
    return {shippedHills(), "hills"};
}

}  // namespace tessera::test
