// libFuzzer target: the heightmap loader on arbitrary bytes, written to a file whose extension
// (which OpenImageIO tries first) follows the bytes' magic number, or else their first byte, so
// the seeds can be plain image files.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>
#include <string_view>

#include <unistd.h>

#include <OpenImageIO/imageio.h>

#include "engine/terrain/Heightmap.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size < 1) return 0;
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    static const char* const kExtensions[] = {".png", ".tif", ".exr"};
    const char* extension = bytes.starts_with("\x89PNG")                                ? ".png"
                            : bytes.starts_with("II*") || bytes.starts_with("MM\0*") ? ".tif"
                            : bytes.starts_with("\x76\x2f\x31\x01")                ? ".exr"
                                                                                    : kExtensions[data[0] % 3];
    const std::string path = "/tmp/tessera-fuzz-" + std::to_string(getpid()) + extension;
    {
        std::ofstream file(path, std::ios::binary);
        file.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    }
    // A 256 texture limit keeps each input's decode small and fast; the checks are the same at 16384.
    OIIO::attribute("threads", 1);
    tessera::terrain::HeightmapOptions options;
    options.maxSize = 256;
    const auto map = tessera::terrain::Heightmap::load(path, options);
    if (map) {
        // A loaded map is finite everywhere and its bounds hold every sample.
        for (float m : map.value().metres())
            if (!(m >= map.value().minHeight() && m <= map.value().maxHeight())) __builtin_trap();
    }
    std::remove(path.c_str());
    return 0;
}
