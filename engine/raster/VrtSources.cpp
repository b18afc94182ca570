// VRT bands and sources against the access policy.
#include "engine/raster/VrtSources.h"

#include <cstring>
#include <filesystem>
#include <memory>
#include <set>

#include <cpl_error.h>
#include <cpl_minixml.h>
#include <cpl_vsi.h>

#include "engine/raster/GdalErrors.h"
#include "engine/raster/Raster.h"

namespace tessera::raster {
namespace {

using core::ErrorCode;

constexpr int kMostDepth = 8;
constexpr const char* kOutsideHint = "; --allow-outside-files allows what a VRT reads outside its folder";

struct XmlFree {
    void operator()(CPLXMLNode* n) const { CPLDestroyXMLNode(n); }
};
using Xml = std::unique_ptr<CPLXMLNode, XmlFree>;

std::string attribute(const CPLXMLNode* n, const char* key) { return CPLGetXMLValue(n, key, ""); }

class Walk {
public:
    Walk(const std::string& name, const AccessPolicy& policy) : mName(name), mPolicy(policy) {}

    core::Status file(const std::string& gdalName, int depth) {
        if (depth > kMostDepth)
            return rasterError(ErrorCode::FileCorrupt, mName, "VRTs nest more than " + std::to_string(kMostDepth) + " deep");
        if (!mSeen.insert(gdalName).second) return core::Ok{};
        ErrorCapture errors;
        Xml root(CPLParseXMLFile(gdalName.c_str()));
        if (!root) return rasterError(ErrorCode::FileCorrupt, mName, "not a readable VRT: " + errors.all());
        const std::filesystem::path folder = std::filesystem::path(gdalName).parent_path();
        return nodes(root.get(), folder.empty() ? "." : folder, depth);
    }

private:
    core::Status nodes(const CPLXMLNode* n, const std::filesystem::path& folder, int depth) {
        for (; n; n = n->psNext) {
            if (n->eType != CXT_Element) continue;
            if (auto s = element(n, folder, depth); !s) return s;
            if (auto s = nodes(n->psChild, folder, depth); !s) return s;
        }
        return core::Ok{};
    }

    core::Status element(const CPLXMLNode* n, const std::filesystem::path& folder, int depth) {
        const std::string tag = n->pszValue;
        if (tag == "VRTRasterBand" && attribute(n, "subClass") == "VRTRawRasterBand" && !mPolicy.outsideFiles) {
            const CPLXMLNode* file = CPLGetXMLNode(n, "SourceFilename");
            if (file && !liesWithin(resolved(file, folder), folder))
                return refuse("band " + attribute(n, "band") + " is a raw band (VRTRawRasterBand) reading '" +
                              attribute(file, nullptr) + "', outside the VRT's folder '" + folder.string() + "', as samples" +
                              kOutsideHint);
        }
        if (tag == "PixelFunctionLanguage" && std::strcmp(CPLGetXMLValue(n, nullptr, ""), "Python") == 0)
            return refuse("a band runs a Python pixel function, which is never run");
        if (tag != "SourceFilename" && tag != "SourceDataset") return core::Ok{};
        const std::string text = attribute(n, nullptr);
        if (text.rfind("<VRTDataset", 0) == 0) {  // a VRT inline as its source's name
            Xml inner(CPLParseXMLString(text.c_str()));
            if (!inner) return rasterError(ErrorCode::FileCorrupt, mName, "a VRT source is an inline VRT that does not parse");
            return nodes(inner.get(), folder, depth + 1);
        }
        const std::string source = resolved(n, folder);
        const bool network = reachesNetwork(source);
        if (network && !mPolicy.network)
            return refuse("source '" + text + "' reaches the network, which is off; --allow-network allows it");
        if (!mPolicy.outsideFiles && !liesWithin(source, folder))
            return refuse("source '" + text + "' lies outside the VRT's folder '" + folder.string() + "'" + kOutsideHint);
        const Description described = describedBy(source);
        if (!network && described == Description::Service && !mPolicy.network)
            return refuse("source '" + text + "' is a GDAL service description, whose tiles come from a server; "
                          "--allow-network allows it");
        return described == Description::Vrt ? file(source, depth + 1) : core::Ok{};
    }

    // A SourceFilename or SourceDataset as GDAL opens it: in the VRT's folder where relativeToVRT
    // says so (GDAL compares attribute names without case: raw bands write "relativetoVRT").
    static std::string resolved(const CPLXMLNode* source, const std::filesystem::path& folder) {
        const std::string text = attribute(source, nullptr);
        return attribute(source, "relativeToVRT") == "1" ? (folder / text).string() : text;
    }

    core::Error refuse(const std::string& what) const {
        return rasterError(ErrorCode::AccessRefused, mName, "VRT refused: " + what);
    }

    const std::string& mName;
    const AccessPolicy& mPolicy;
    std::set<std::string> mSeen;
};

}  // namespace

Description describedBy(const std::string& gdalName) {
    registerGdal();
    ErrorCapture quiet;  // what cannot be opened here is the reader's to report
    VSILFILE* f = VSIFOpenL(gdalName.c_str(), "rb");
    if (!f) return Description::None;
    char head[512] = {};
    const std::size_t n = VSIFReadL(head, 1, sizeof head - 1, f);
    VSIFCloseL(f);
    std::string_view text(head, n);
    const std::size_t start = text.find_first_not_of(" \t\r\n\xEF\xBB\xBF");
    if (start == std::string_view::npos) return Description::None;
    text.remove_prefix(start);
    if (text.rfind("<VRTDataset", 0) == 0) return Description::Vrt;
    for (std::string_view service : {"<GDAL_WMS", "<GDAL_WMTS", "<WCS_GDAL"})
        if (text.rfind(service, 0) == 0) return Description::Service;
    return Description::None;
}

core::Status checkVrt(const std::string& gdalName, const std::string& name, const AccessPolicy& policy) {
    return Walk(name, policy).file(gdalName, 0);
}

}  // namespace tessera::raster
