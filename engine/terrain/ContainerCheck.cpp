// PNG chunk, OpenEXR attribute and TIFF directory sizes against the file's size.
#include "engine/terrain/ContainerCheck.h"

#include <cstring>

namespace tessera::terrain {
namespace {

// `at`: where the declared bytes would begin.
core::Error past(const std::string& name, const std::string& what, std::uint64_t declared, std::uint64_t at,
                 std::uint64_t size) {
    return core::makeError(core::ErrorCode::FileCorrupt,
                           "heightmap '" + name + "': truncated or corrupt: " + what + " declares " +
                               std::to_string(declared) + " bytes at offset " + std::to_string(at) +
                               ", past the end of the file (" + std::to_string(size) + " bytes)");
}

std::uint32_t bigEndian(const unsigned char* b) { return std::uint32_t(b[0]) << 24 | b[1] << 16 | b[2] << 8 | b[3]; }
std::int32_t littleEndian(const unsigned char* b) {
    return static_cast<std::int32_t>(std::uint32_t(b[0]) | b[1] << 8 | b[2] << 16 | std::uint32_t(b[3]) << 24);
}

core::Result<DeclaredSize> checkPng(const ReadAt& read, std::uint64_t size, const std::string& name) {
    DeclaredSize declared;
    for (std::uint64_t at = 8; at < size;) {
        unsigned char head[8];
        if (!read(at, head, sizeof head)) return past(name, "a chunk header", 8, at, size);
        const std::uint64_t length = bigEndian(head);
        const std::string type(reinterpret_cast<const char*>(head + 4), 4);
        if (at + 12 + length > size) return past(name, "chunk '" + type + "'", length, at + 8, size);
        unsigned char ihdr[8];
        if (type == "IHDR" && length >= 8 && read(at + 8, ihdr, sizeof ihdr))
            declared = {bigEndian(ihdr), bigEndian(ihdr + 4)};
        if (type == "IEND") break;
        at += 12 + length;  // length, type, data, CRC
    }
    return declared;
}

// A NUL-terminated name of at most 255 characters at `at`, as OpenEXR reads attribute and type
// names; false when the name runs on or past the end.
bool readName(const ReadAt& read, std::uint64_t& at, std::uint64_t size, std::string& out) {
    out.clear();
    for (char c = 1; at < size && out.size() < 256;) {
        if (!read(at++, &c, 1)) return false;
        if (c == '\0') return true;
        out += c;
    }
    return false;
}

core::Result<DeclaredSize> checkExr(const ReadAt& read, std::uint64_t size, const std::string& name) {
    DeclaredSize declared;
    unsigned char version[4];
    if (!read(4, version, sizeof version)) return past(name, "the version field", 4, 4, size);
    const bool multipart = version[1] & 0x10;  // bit 12: headers follow one another, an empty one ends them
    std::uint64_t at = 8;
    while (true) {
        std::string attribute, type;
        bool any = false;
        while (true) {
            if (!readName(read, at, size, attribute)) return past(name, "an attribute name", 1, at, size);
            if (attribute.empty()) break;  // the end of this header
            any = true;
            if (!readName(read, at, size, type)) return past(name, "attribute '" + attribute + "'", 1, at, size);
            unsigned char s[4];
            if (!read(at, s, sizeof s)) return past(name, "attribute '" + attribute + "'", 4, at, size);
            const std::uint32_t length = static_cast<std::uint32_t>(littleEndian(s));
            at += 4;
            if (length > size - at) return past(name, "attribute '" + attribute + "'", length, at, size);
            unsigned char box[16];  // box2i: xMin, yMin, xMax, yMax
            if (attribute == "dataWindow" && type == "box2i" && length == 16 && read(at, box, sizeof box))
                declared = {std::int64_t(littleEndian(box + 8)) - littleEndian(box) + 1,
                            std::int64_t(littleEndian(box + 12)) - littleEndian(box + 4) + 1};
            at += length;
        }
        if (!multipart || !any) return declared;
    }
}

// Classic TIFF's first image file directory: each entry's values (count times its type's size)
// inside the file, and the image width and length tags.
core::Result<DeclaredSize> checkTiff(const ReadAt& read, std::uint64_t size, const std::string& name, bool big) {
    const auto u16 = [&](const unsigned char* b) { return big ? std::uint32_t(b[0]) << 8 | b[1] : std::uint32_t(b[1]) << 8 | b[0]; };
    const auto u32 = [&](const unsigned char* b) {
        return big ? bigEndian(b) : static_cast<std::uint32_t>(littleEndian(b));
    };
    unsigned char head[8];
    if (!read(0, head, sizeof head)) return past(name, "the header", 8, 0, size);
    const std::uint64_t ifd = u32(head + 4);
    unsigned char count[2];
    if (!read(ifd, count, sizeof count)) return past(name, "the first directory", 2, ifd, size);
    const std::uint64_t entries = u16(count);
    if (ifd + 2 + 12 * entries > size) return past(name, "the first directory", 12 * entries, ifd + 2, size);
    constexpr std::uint64_t kTypeSize[] = {0, 1, 1, 2, 4, 8, 1, 1, 2, 4, 8, 4, 8, 4};
    DeclaredSize declared;
    for (std::uint64_t i = 0; i < entries; ++i) {
        unsigned char e[12];  // tag, type, count, value or offset
        if (!read(ifd + 2 + 12 * i, e, sizeof e)) return past(name, "a directory entry", 12, ifd + 2 + 12 * i, size);
        const std::uint32_t tag = u16(e), type = u16(e + 2);
        const std::uint64_t bytes = std::uint64_t(u32(e + 4)) * (type < 14 ? kTypeSize[type] : 0);
        if (bytes > 4 && u32(e + 8) + bytes > size)
            return past(name, "tag " + std::to_string(tag), bytes, u32(e + 8), size);
        const std::int64_t value = type == 3 ? u16(e + 8) : u32(e + 8);  // SHORT or LONG, inline
        if (tag == 256) declared.width = value;
        if (tag == 257) declared.height = value;
    }
    return declared;
}

}  // namespace

core::Result<DeclaredSize> checkDeclaredSizes(const ReadAt& read, std::uint64_t size, const std::string& name) {
    unsigned char magic[8] = {};
    if (!read(0, magic, size < 8 ? size : 8)) return DeclaredSize{};
    if (size >= 8 && std::memcmp(magic, "\x89PNG\r\n\x1a\n", 8) == 0) return checkPng(read, size, name);
    if (size >= 8 && std::memcmp(magic, "\x76\x2f\x31\x01", 4) == 0) return checkExr(read, size, name);
    if (size >= 8 && std::memcmp(magic, "II*\0", 4) == 0) return checkTiff(read, size, name, false);
    if (size >= 8 && std::memcmp(magic, "MM\0*", 4) == 0) return checkTiff(read, size, name, true);
    return DeclaredSize{};
}

}  // namespace tessera::terrain
