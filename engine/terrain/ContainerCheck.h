// A cheap look at an image file's own structure before a decoder sees it: every PNG chunk, every
// OpenEXR header attribute and every value of a TIFF's first directory must fit inside the file,
// and the declared image size is read out so it can be refused before any decoder allocates for
// it. Decoders allocate (and zero) what a chunk, attribute, tag or size declares before finding the
// file too short: OpenEXR 3.1 resizes a string attribute to its declared size, up to 2 GiB, for a
// 500-byte file. The layouts: PNG (ISO/IEC 15948, section 5), OpenEXR's file layout document
// (magic, version, attributes of name, type, size, value) and TIFF 6.0 (section 2: the header and
// image file directories; BigTIFF is left to libtiff).
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "engine/core/Result.h"

namespace tessera::terrain {

/// Reads n bytes at offset into out; false when they are not there.
using ReadAt = std::function<bool(std::uint64_t offset, void* out, std::size_t n)>;

/// The image size a PNG's IHDR or an OpenEXR's dataWindow declares; zero where not found.
struct DeclaredSize {
    std::int64_t width = 0, height = 0;
};

/// FileCorrupt naming `name`, the chunk or attribute and the sizes when one reaches past `size`
/// bytes; else the declared image size (zero for files that are neither PNG nor OpenEXR: their
/// decoders judge them).
core::Result<DeclaredSize> checkDeclaredSizes(const ReadAt& read, std::uint64_t size, const std::string& name);

}  // namespace tessera::terrain
