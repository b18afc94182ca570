// Test terrain loading.
#include "tests/gl/TestTerrain.h"

#include <filesystem>

#include <gtest/gtest.h>

namespace tessera::test {

terrain::Heightmap shippedHills() {
    return terrain::Heightmap::load(TESSERA_HEIGHTMAPS "/hills_257.png", terrain::squareTexels(0.02, 0.0, 30.0, 16384)).value();
}

terrain::Heightmap shippedHillsNonSquare() {
    auto options = terrain::squareTexels(0.02, 0.0, 30.0, 16384);
    options.texelSize = glm::dvec2(30.0, 45.0);
    return terrain::Heightmap::load(TESSERA_HEIGHTMAPS "/hills_257.png", options).value();
}

TestTerrain realOrShipped() {
    const std::filesystem::path puget = TESSERA_SHARED_HEIGHTMAPS "/puget_sound/ps_height_1k.png";
    // Without ../shared the shipped map stands in; a shared file that is there but does not load
    // is a failure (the test still runs, on the shipped map, so its other checks report too).
    if (std::filesystem::exists(puget)) {
        auto map = terrain::Heightmap::load(puget, terrain::squareTexels(0.1, 0.0, 160.0, 16384));
        if (map) {
            auto crop = map.value().crop(672, 400, 257, 257);
            if (crop) return {std::move(crop).value(), "puget_sound around Rainier"};
            ADD_FAILURE() << crop.error().message;
        } else {
            ADD_FAILURE() << "the shared map is present but does not load: " << map.error().message;
        }
    }
    return {shippedHills(), "hills"};
}

}  // namespace tessera::test
