#include "engine/raster/Imagery.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <span>

#include <cpl_string.h>
#include <gdal_alg.h>
#include <gdal_priv.h>
#include <gdal_utils.h>
#include <ogr_spatialref.h>

#include "engine/raster/GdalErrors.h"
#include "engine/raster/GdalOpen.h"
#include "engine/raster/SourceAccess.h"
#include "engine/raster/SourceCache.h"

namespace tessera::raster {
namespace {

using core::ErrorCode;

core::Error imageryError(ErrorCode code, const std::string& name, const std::string& reason) {
    return core::makeError(code, "imagery '" + name + "': " + reason);
}

// The map's extent in its CRS: its texels' areas, whatever way its geotransform runs.
struct Extent {
    double west, south, east, north;
};
Extent extentOf(const GeoReference& g, int width, int height) {
    const auto& t = g.transform;
    const double x0 = t[0], x1 = t[0] + width * t[1], y0 = t[3], y1 = t[3] + height * t[5];
    return {std::min(x0, x1), std::min(y0, y1), std::max(x0, x1), std::max(y0, y1)};
}

// The image's own resolution in the map's CRS (GDALSuggestedWarpOutput), as pixels over the
// map's extent, scaled to at most maxSide a side.
core::Result<glm::ivec2> warpedSize(GDALDatasetH image, const std::string& wkt, const Extent& e, int maxSide,
                                    const std::string& name) {
    const char* options[] = {nullptr, nullptr};
    const std::string dst = "DST_SRS=" + wkt;
    options[0] = dst.c_str();
    void* transformer = GDALCreateGenImgProjTransformer2(image, nullptr, const_cast<char**>(options));
    if (!transformer) return imageryError(ErrorCode::UnsupportedFormat, name, "cannot be transformed into the map's CRS");
    double gt[6];
    int pixels = 0, lines = 0;
    const CPLErr err = GDALSuggestedWarpOutput(image, GDALGenImgProjTransform, transformer, gt, &pixels, &lines);
    GDALDestroyGenImgProjTransformer(transformer);
    if (err != CE_None || !(gt[1] > 0.0))
        return imageryError(ErrorCode::UnsupportedFormat, name, "has no extent in the map's CRS");
    const double w = std::ceil((e.east - e.west) / gt[1]), h = std::ceil((e.north - e.south) / std::abs(gt[5]));
    const double scale = std::min(1.0, maxSide / std::max(w, h));
    return glm::ivec2(std::max(1.0, std::round(w * scale)), std::max(1.0, std::round(h * scale)));
}

// gdalwarp into memory: the map's CRS and extent at `size`, bilinear; pixels the image does not
// cover are 0 (black).
core::Result<GDALDatasetUniquePtr> warp(GDALDatasetH image, const GeoReference& geo, const Extent& e, glm::ivec2 size, const std::string& name) {
    char bounds[128];
    std::snprintf(bounds, sizeof bounds, "%.17g %.17g %.17g %.17g", e.west, e.south, e.east, e.north);
    const CPLStringList te(CSLTokenizeString(bounds));
    const std::vector<std::string> args = {"-of", "MEM", "-t_srs", geo.wkt, "-te", te[0], te[1], te[2], te[3], "-ts",
                                           std::to_string(size.x), std::to_string(size.y), "-r", "bilinear"};
    CPLStringList argv;
    for (const std::string& a : args) argv.AddString(a.c_str());
    GDALWarpAppOptions* options = GDALWarpAppOptionsNew(argv.List(), nullptr);
    int usageError = 0;
    ErrorCapture errors;
    GDALDatasetUniquePtr out(GDALDataset::FromHandle(GDALWarp("", nullptr, 1, &image, options, &usageError)));
    GDALWarpAppOptionsFree(options);
    if (!out) return imageryError(ErrorCode::UnsupportedFormat, name, "cannot be warped onto the map: " + errors.all());
    return out;
}

}  // namespace

core::Result<Imagery> loadImagery(const std::string& name, const DrapeTarget& target) {
    auto source = resolveSource(name, accessPolicy());
    if (!source) return source.error();
    if (source.value().local && !std::filesystem::exists(name)) return imageryError(ErrorCode::FileUnreadable, name, "no such file");
    ErrorCapture errors;
    auto opened = openSource(source.value(), "imagery", errors);
    if (!opened) return opened.error();
    GDALDataset* dataset = opened.value().get();
    GDALDatasetH ds = GDALDataset::ToHandle(dataset);
    const int bands = dataset->GetRasterCount();
    if (bands != 1 && bands != 3 && bands != 4)
        return imageryError(ErrorCode::UnsupportedFormat, name,
                            "has " + std::to_string(bands) + " bands: imagery is grey (1), RGB (3) or RGBA (4)");
    for (int b = 1; b <= bands; ++b)
        if (dataset->GetRasterBand(b)->GetRasterDataType() != GDT_Byte)
            return imageryError(ErrorCode::UnsupportedFormat, name,
                                std::string("band ") + std::to_string(b) + " is " +
                                    GDALGetDataTypeName(dataset->GetRasterBand(b)->GetRasterDataType()) + ": imagery is 8-bit");

    Imagery img;
    img.name = name;
    double gt[6];
    const OGRSpatialReference* srs = dataset->GetSpatialRef();
    const bool imageGeo = srs && dataset->GetGeoTransform(gt) == CE_None;
    const bool mapGeo = target.geo && !target.geo->wkt.empty();
    const bool warped = imageGeo && mapGeo;
    Extent extent{};
    if (warped) {
        extent = extentOf(*target.geo, target.mapWidth, target.mapHeight);
        auto size = warpedSize(ds, target.geo->wkt, extent, target.maxSide, name);
        if (!size) return size.error();
        img.width = size.value().x;
        img.height = size.value().y;
        OGRSpatialReference mapSrs;
        mapSrs.importFromWkt(target.geo->wkt.c_str());
        img.alignment = srs->IsSame(&mapSrs) ? "on the map's grid by both georeferencings"
                                             : "reprojected from " + std::string(srs->GetName() ? srs->GetName() : "its CRS") +
                                                   " onto the map's grid";
    } else {
        const double scale = std::min(1.0, double(target.maxSide) / std::max(dataset->GetRasterXSize(), dataset->GetRasterYSize()));
        img.width = std::max(1, int(std::round(dataset->GetRasterXSize() * scale)));
        img.height = std::max(1, int(std::round(dataset->GetRasterYSize() * scale)));
        img.alignment = "stretched over the map";
        img.warnings.push_back("imagery '" + name + "': stretched over the map's extent, as " +
                               (imageGeo ? std::string("the map is") : mapGeo ? "the imagery is" : "neither the map nor the imagery is") +
                               " georeferenced");
    }
    img.rgba.assign(std::size_t(img.width) * img.height * 4, 255);
    // From a server, the finished pixels are one cache entry, under the map's grid they lie on.
    std::optional<BlockCache> cache = openSourceCache(
        source.value(), *dataset,
        "imagery " + std::to_string(img.width) + "x" + std::to_string(img.height) + " on " + std::to_string(target.mapWidth) + "x" +
            std::to_string(target.mapHeight) + (warped ? " texels of " + target.geo->wkt : " texels, stretched"),
        img.warnings);
    const std::string block = "rgba";
    if (cache && cache->get(block, std::as_writable_bytes(std::span(img.rgba)))) {
        img.cache = cache->counts();
        return img;
    }
    GDALDatasetUniquePtr warpedImage;
    GDALDataset* read = dataset;
    if (warped) {
        auto w = warp(ds, *target.geo, extent, {img.width, img.height}, name);
        if (!w) return w.error();
        warpedImage = std::move(w).value();
        read = warpedImage.get();
    }
    // Grey fills all three channels; alpha is opaque unless the image gives one.
    GDALRasterIOExtraArg extra;
    INIT_RASTERIO_EXTRA_ARG(extra);
    extra.eResampleAlg = GRIORA_Bilinear;
    const int channels[4] = {1, bands == 1 ? 1 : 2, bands == 1 ? 1 : 3, 4};
    for (int c = 0; c < (bands == 4 ? 4 : 3); ++c) {
        GDALRasterBand* band = read->GetRasterBand(channels[c]);
        if (band->RasterIO(GF_Read, 0, 0, read->GetRasterXSize(), read->GetRasterYSize(), img.rgba.data() + c, img.width, img.height,
                           GDT_Byte, 4, std::int64_t(img.width) * 4, &extra) != CE_None)
            return imageryError(source.value().network ? ErrorCode::SourceUnreachable : ErrorCode::FileCorrupt, name,
                                "pixels could not be read: " + errors.all());
    }
    if (cache) {
        cache->put(block, std::as_bytes(std::span(img.rgba)));
        cache->trim();
        img.cache = cache->counts();
    }
    for (const std::string& w : errors.warnings) img.warnings.push_back("imagery '" + name + "': " + w);
    return img;
}

}  // namespace tessera::raster
