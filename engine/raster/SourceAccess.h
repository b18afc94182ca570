// What reading a heightmap may touch. Maps and scenes are passed around, so a file from someone
// else is data, not a grant: by default a read touches only the files it names and their sidecars
// (a VRT's sources in its own folder), and never the network. GDAL's configuration for this is set
// once per process, before its drivers are registered (GDAL's configuration options: "GDAL_SKIP",
// "GDAL_VRT_ENABLE_PYTHON", "CPL_VSIL_CURL_ALLOWED_EXTENSIONS", and a CPLHTTPFetch callback that
// refuses), beneath Tessera's own checks of each name and VRT.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "engine/core/Result.h"
#include "engine/raster/BlockCache.h"

namespace tessera::raster {

struct AccessPolicy {
    /// --allow-network: URLs, GDAL service descriptions and connection strings, network drivers.
    bool network = false;
    /// --allow-outside-files: what a dataset reads outside the named file's folder: a VRT's raw
    /// bands' files (any file's bytes as samples) and sources, other formats' listed files.
    bool outsideFiles = false;
    /// --network-timeout: the longest one request may take, connecting included.
    double timeoutSeconds = 30.0;
    /// --cache, --cache-size, --cache-max-age: where blocks read from a server are kept.
    CachePolicy cache;
};

/// Sets GDAL's configuration for `policy` and registers its drivers. Only the first call in a
/// process (or the first read, which takes the default policy) takes effect; false for later ones.
bool configureAccess(const AccessPolicy& policy);
/// The policy GDAL was configured with (the default until configureAccess()).
const AccessPolicy& accessPolicy();
/// Registers GDAL's drivers under the configured policy (the default where none was): safe from
/// any thread, and what every read calls first.
void registerGdal();

/// A heightmap as named on a command line or in a scene, and as GDAL opens it.
struct Source {
    std::string name;      // as given: errors name it
    std::string gdalName;  // an http(s) URL under /vsicurl/ (read by range requests), else the name
    bool local = false;    // a path on this machine, read as a file
    bool network = false;  // reaches past this machine's files
    bool service = false;  // a GDAL_WMS, GDAL_WMTS or WCS_GDAL description: tiles with no validator
};

/// Whether `text` is a URL, a GDAL /vsi path or a DRIVER:... connection string rather than a path.
bool isConnectionName(std::string_view text);
/// What `name` is. AccessRefused, naming it and the option that allows it, where it reaches the
/// network (a URL, a network /vsi path, any connection string but an archive of a local file, a
/// local GDAL_WMS or GDAL_WMTS service description) without policy.network, or where it is a VRT
/// that reads what policy.outsideFiles guards (VrtSources.h).
core::Result<Source> resolveSource(const std::string& name, const AccessPolicy& policy);
/// After GDAL opened a local source: every file GDAL says the dataset reads (GetFileList) lies in
/// the named file's folder, unless policy.outsideFiles; none reaches the network unless policy.network.
core::Status checkFileList(char** files, const Source& source, const AccessPolicy& policy);

/// Requests made and bytes downloaded through GDAL's network handlers since the process began
/// (VSINetworkStats, on under policy.network; zero, and nothing asked of GDAL, otherwise).
struct Traffic {
    std::int64_t requests = 0, bytes = 0;
    Traffic operator-(const Traffic& earlier) const { return {requests - earlier.requests, bytes - earlier.bytes}; }
};
Traffic networkTraffic();

/// What reading a source on a server took: its traffic (networkTraffic() over the load, the probe
/// and the VRT's reading included; none for a service description, whose tiles GDAL's WMS driver
/// fetches outside the network statistics, so that no count reads as 0 requests), and the load's
/// wall time from the probe to its last row, which the command waited for (fetching, decoding and
/// the cache's reading), and what the block cache found, where it was on.
struct Fetched {
    std::optional<Traffic> traffic;
    /// How the log and the report word a traffic that is none.
    static constexpr std::string_view kNotCounted = "requests not counted (GDAL's WMS driver)";
    double waitMs = 0.0;
    std::optional<CacheCounts> cache;
};

/// Whether `text` reaches the network: a scheme://, a network /vsi handler, anywhere in it.
bool reachesNetwork(std::string_view text);
/// Whether `path` lies inside `folder` once both are resolved (symbolic links and "..").
bool liesWithin(const std::filesystem::path& path, const std::filesystem::path& folder);

}  // namespace tessera::raster
