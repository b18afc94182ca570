// libFuzzer target: the heightmap loader on arbitrary bytes, decoded from memory (GDAL's /vsimem/
// or OpenImageIO's proxy for OpenEXR; no file is written) under a name whose extension follows
// the bytes' magic number, or else their first byte, so the seeds can be plain image files. The
// last byte picks void filling and the colour encoding, so both paths are fuzzed too.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include <OpenImageIO/imageio.h>

#include "engine/terrain/Heightmap.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    OIIO::attribute("threads", 1);  // once, not per input
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size < 1) return 0;
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    static const char* const kNames[] = {"input.png", "input.tif", "input.exr"};
    const char* name = bytes.starts_with("\x89PNG")                                ? "input.png"
                       : bytes.starts_with("II*") || bytes.starts_with("MM\0*") ? "input.tif"
                       : bytes.starts_with("\x76\x2f\x31\x01")                ? "input.exr"
                                                                               : kNames[data[0] % 3];
    // A 256 side limit keeps each input's decode small and fast; the checks are the same at 16384.
    tessera::terrain::HeightmapOptions options;
    options.maxSize = 256;
    options.fillVoids = data[size - 1] & 1;
    options.encoding = static_cast<tessera::raster::Encoding>((data[size - 1] >> 1) % 3);
    const auto map = tessera::terrain::Heightmap::decode(bytes, name, options);
    if (map) {
        // A loaded map is finite everywhere and its bounds hold every sample.
        for (float m : map.value().metres())
            if (!(m >= map.value().minHeight() && m <= map.value().maxHeight())) __builtin_trap();
    }
    return 0;
}
