// The access policy, GDAL's configuration for it, and what a heightmap name reaches.
#include "engine/raster/SourceAccess.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdlib>
#include <mutex>

#include <cpl_conv.h>
#include <cpl_json.h>
#include <cpl_http.h>
#include <cpl_multiproc.h>
#include <cpl_vsi.h>
#include <gdal.h>

#include "engine/raster/GdalErrors.h"
#include "engine/raster/Raster.h"
#include "engine/raster/VrtSources.h"

namespace tessera::raster {
namespace {

using core::ErrorCode;

std::once_flag gOnce;
AccessPolicy gPolicy;

// GDAL's raster drivers that read from a server whatever their input names (GDAL 3.6).
constexpr const char* kNetworkDrivers = "WMS WMTS WCS HTTP EEDAI PLMOSAIC DAAS OGCAPI STACTA STACIT NGW";

// CPLHTTPFetch() with the network off: drivers that fetch through it get this failure instead.
CPLHTTPResult* refuseFetch(const char* url, CSLConstList, GDALProgressFunc, void*, CPLHTTPFetchWriteFunc, void*, void*) {
    auto* result = static_cast<CPLHTTPResult*>(CPLCalloc(1, sizeof(CPLHTTPResult)));
    result->nStatus = 1;
    result->pszErrBuf = CPLStrdup((std::string("network access is off: '") + (url ? url : "") + "' was not fetched").c_str());
    return result;
}

void configure(const AccessPolicy& policy) {
    gPolicy = policy;
    CPLSetConfigOption("GDAL_PAM_ENABLED", "NO");  // never write an .aux.xml beside a map
    // Python pixel functions run code a VRT carries: never, whatever else is allowed.
    CPLSetConfigOption("GDAL_VRT_ENABLE_PYTHON", "NO");
    // Read from GDAL 3.10 on; 3.6 (Debian bookworm) has no gate on raw bands, and the VRT walk
    // (VrtSources.h) is the one check there.
    CPLSetConfigOption("GDAL_VRT_ENABLE_RAWRASTERBAND", policy.outsideFiles ? "YES" : "NO");
    if (policy.network) {
        const std::string timeout = std::to_string(policy.timeoutSeconds);
        CPLSetConfigOption("GDAL_HTTP_TIMEOUT", timeout.c_str());
        CPLSetConfigOption("GDAL_HTTP_CONNECTTIMEOUT", timeout.c_str());
        // Only 429 and 5xx answers are retried: a stall costs one timeout, not three.
        CPLSetConfigOption("GDAL_HTTP_MAX_RETRY", "2");
        CPLSetConfigOption("GDAL_HTTP_RETRY_DELAY", "0.5");
        // No directory listings: a COG is its one file, and a server's listing is not its sidecars.
        CPLSetConfigOption("GDAL_DISABLE_READDIR_ON_OPEN", "EMPTY_DIR");
        CPLSetConfigOption("CPL_VSIL_NETWORK_STATS_ENABLED", "YES");
    } else {
        CPLSetConfigOption("GDAL_SKIP", kNetworkDrivers);
        // /vsicurl/ and the cloud handlers open only names with an allowed extension: none is.
        CPLSetConfigOption("CPL_VSIL_CURL_ALLOWED_EXTENSIONS", ".tessera-network-is-off");
        CPLHTTPSetFetchCallback(&refuseFetch, nullptr);
    }
    // Each block is read once, straight into the map: a cache would only add to the peak.
    GDALSetCacheMax64(std::int64_t(64) << 20);
    GDALAllRegister();
    // GDAL keeps the calling thread's error context in thread-local storage until the thread
    // ends; freed at exit, the process ends with nothing allocated that only TLS reaches.
    std::atexit([] { CPLCleanupTLS(); });
}

std::string lower(std::string_view text) {
    std::string out(text);
    for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

bool startsWith(std::string_view text, std::string_view prefix) { return text.substr(0, prefix.size()) == prefix; }

// GDAL's archive handlers: a file inside a local archive is a local file.
bool archiveName(std::string_view text) {
    for (std::string_view prefix : {"/vsizip/", "/vsigzip/", "/vsitar/", "/vsitgz/"})
        if (startsWith(text, prefix)) return true;
    return false;
}

core::Error refusedNetwork(const std::string& name, const std::string& what) {
    return rasterError(ErrorCode::AccessRefused, name,
                       what + ", and network access is off; --allow-network allows it (on the command line only: a "
                              "scene file cannot grant it)");
}

// A file on a server answers a request for its size, or the source cannot be reached: GDAL's
// words say why (an HTTP status, 0 where nothing answered). /vsicurl/ says nothing of a status it
// got; where it says nothing, one HEAD request through GDAL's HTTP client asks for it.
core::Status probe(const Source& s, const std::string& url) {
    ErrorCapture errors;
    VSIStatBufL stat;
    if (VSIStatExL(s.gdalName.c_str(), &stat, VSI_STAT_EXISTS_FLAG | VSI_STAT_SIZE_FLAG) == 0) return core::Ok{};
    std::string why;
    if (!errors.warnings.empty()) {
        why = errors.warnings.back();
    } else {
        const char* options[] = {"NO_BODY=YES", nullptr};
        CPLHTTPResult* head = CPLHTTPFetch(url.c_str(), const_cast<char**>(options));
        why = head && head->pszErrBuf ? head->pszErrBuf : "the server answered, but not with the file";
        CPLHTTPDestroyResult(head);
    }
    if (why.size() >= 3 && why.compare(why.size() - 3, 3, ": 0") == 0)
        why += " (nothing answered: no connection, or no answer within --network-timeout)";
    return rasterError(ErrorCode::SourceUnreachable, s.name, "cannot be reached: " + why);
}

}  // namespace

bool configureAccess(const AccessPolicy& policy) {
    bool first = false;
    std::call_once(gOnce, [&] {
        configure(policy);
        first = true;
    });
    return first;
}

const AccessPolicy& accessPolicy() { return gPolicy; }

void registerGdal() { configureAccess(AccessPolicy{}); }

Traffic networkTraffic() {
    if (!gPolicy.network) return {};  // GDAL keeps no statistics then
    char* json = VSINetworkStatsGetAsSerializedJSON(nullptr);
    CPLJSONDocument doc;
    const bool parsed = json && doc.LoadMemory(std::string(json));
    CPLFree(json);
    Traffic t;
    if (!parsed) return t;
    for (const CPLJSONObject& method : doc.GetRoot().GetObj("methods").GetChildren()) {
        t.requests += method.GetLong("count");
        t.bytes += method.GetLong("downloaded_bytes");
    }
    return t;
}

bool reachesNetwork(std::string_view text) {
    const std::string t = lower(text);
    if (t.find("://") != std::string::npos) return true;
    for (std::string_view handler : {"/vsicurl", "/vsis3", "/vsigs", "/vsiaz", "/vsiadls", "/vsioss", "/vsiswift",
                                     "/vsiwebhdfs", "/vsihdfs"})
        if (t.find(handler) != std::string::npos) return true;
    return false;
}

bool isConnectionName(std::string_view text) {
    if (startsWith(text, "/vsi") || text.find("://") != std::string_view::npos) return true;
    // DRIVER:rest, the driver's name two or more letters, digits or underscores.
    const std::size_t colon = text.find(':');
    if (colon == std::string_view::npos || colon < 2) return false;
    return std::all_of(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(colon),
                       [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
}

bool liesWithin(const std::filesystem::path& path, const std::filesystem::path& folder) {
    std::error_code ec;
    const bool vsi = startsWith(path.string(), "/vsi");
    const std::filesystem::path p = vsi ? path.lexically_normal() : std::filesystem::weakly_canonical(path, ec);
    const std::filesystem::path here = folder.empty() ? "." : folder;
    const std::filesystem::path f = vsi ? here.lexically_normal() : std::filesystem::weakly_canonical(here, ec);
    if (ec) return false;
    auto pi = p.begin();
    for (auto fi = f.begin(); fi != f.end(); ++fi, ++pi)
        if (fi->empty()) break;  // a folder's trailing separator
        else if (pi == p.end() || *pi != *fi) return false;
    return pi != p.end();
}

core::Result<Source> resolveSource(const std::string& name, const AccessPolicy& policy) {
    registerGdal();  // the probe and the VRT walk are GDAL reads, beneath its configuration
    Source s;
    s.name = name;
    s.gdalName = name;
    const std::string scheme = lower(name.substr(0, 8));
    if (startsWith(scheme, "http://") || startsWith(scheme, "https://")) {
        s.network = true;
        s.gdalName = "/vsicurl/" + name;
    } else if (isConnectionName(name)) {
        s.network = reachesNetwork(name) || !archiveName(name);
    } else {
        s.local = true;
    }
    if (s.network && !policy.network)
        return refusedNetwork(name, s.gdalName == name ? "a GDAL connection string can reach any server" : "is a URL");
    if (s.local && !std::filesystem::exists(name)) return s;  // the load names what is missing
    if (startsWith(s.gdalName, "/vsicurl/"))
        if (auto reached = probe(s, s.gdalName.substr(9)); !reached) return reached.error();
    switch (describedBy(s.gdalName)) {
        case Description::Service:
            s.network = s.service = true;
            if (!policy.network) return refusedNetwork(name, "is a GDAL service description, whose tiles come from a server");
            break;
        case Description::Vrt:
            if (auto checked = checkVrt(s.gdalName, name, policy); !checked) return checked.error();
            break;
        case Description::None:
            break;
    }
    return s;
}

core::Status checkFileList(char** files, const Source& source, const AccessPolicy& policy) {
    if (!source.local) return core::Ok{};
    const std::filesystem::path folder = std::filesystem::path(source.name).parent_path();
    for (char** f = files; f && *f; ++f) {
        const std::string file = *f;
        if (reachesNetwork(file) && !policy.network) return refusedNetwork(source.name, "reads '" + file + "'");
        if (!policy.outsideFiles && !liesWithin(file, folder))
            return rasterError(ErrorCode::AccessRefused, source.name,
                               "reads '" + file + "', outside its folder; --allow-outside-files allows it");
    }
    return core::Ok{};
}

}  // namespace tessera::raster
