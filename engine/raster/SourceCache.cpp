#include "engine/raster/SourceCache.h"

#include <filesystem>
#include <system_error>

#include <cpl_string.h>
#include <cpl_vsi.h>
#include <gdal_priv.h>

namespace tessera::raster {
namespace {

// What a file the dataset reads is now: a server's validator (empty where it gives none), or a
// local file's first 64 KiB (a service description whole, so that an edited one misses).
std::string version(const std::string& file) {
    if (file.rfind("/vsicurl/", 0) == 0) {
        char** headers = VSIGetFileMetadata(file.c_str(), "HEADERS", nullptr);
        const char* etag = CSLFetchNameValue(headers, "ETag");
        const char* modified = CSLFetchNameValue(headers, "Last-Modified");
        const char* length = CSLFetchNameValue(headers, "Content-Length");
        std::string v = etag       ? "etag " + std::string(etag)
                        : modified ? "modified " + std::string(modified) + " length " + (length ? length : "?")
                                   : "";
        CSLDestroy(headers);
        return v;
    }
    VSILFILE* f = VSIFOpenL(file.c_str(), "rb");
    if (!f) return "";
    std::string text(1 << 16, '\0');
    text.resize(VSIFReadL(text.data(), 1, text.size(), f));
    VSIFCloseL(f);
    return "bytes " + text;
}

}  // namespace

std::optional<BlockCache> openSourceCache(const Source& source, GDALDataset& dataset, const std::string& what,
                                          std::vector<std::string>& warnings) {
    const CachePolicy& policy = accessPolicy().cache;
    if (!source.network || !policy.on()) return std::nullopt;
    std::error_code error;
    std::filesystem::create_directories(policy.folder, error);
    if (error || !std::filesystem::is_directory(policy.folder)) {
        warnings.push_back("cache folder '" + policy.folder.string() + "' cannot be made (" +
                           (error ? error.message() : "not a folder") + "): reading without a cache");
        return std::nullopt;
    }
    std::string identity = source.gdalName + "\n" + what;
    bool validated = !source.service;
    char** files = dataset.GetFileList();
    if (CSLCount(files) == 0) files = CSLAddString(files, source.gdalName.c_str());
    for (char** f = files; *f; ++f) {
        const std::string v = version(*f);
        identity += "\n" + std::string(*f) + " " + v;
        validated = validated && std::string_view(*f).rfind("/vsicurl/", 0) == 0 && !v.empty();
    }
    CSLDestroy(files);
    return BlockCache(policy, std::move(identity), validated);
}

}  // namespace tessera::raster
