// Georeferencing: Snyder, "Map Projections: A Working Manual" (USGS 1987), eqs. 4-18 and 4-20
// for the radii of curvature behind metres per degree.
#include "engine/raster/GeoReference.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <gdal_priv.h>
#include <ogr_spatialref.h>

namespace tessera::raster {

glm::dvec2 geographicSpacing(double dLon, double dLat, double latitude, double a, double invF) {
    constexpr double kRadiansPerDegree = 3.14159265358979323846 / 180.0;
    const double f = invF > 0.0 ? 1.0 / invF : 0.0, e2 = f * (2.0 - f);
    const double phi = latitude * kRadiansPerDegree, s = std::sin(phi);
    const double w = 1.0 - e2 * s * s;
    const double primeVertical = a / std::sqrt(w), meridional = a * (1.0 - e2) / (w * std::sqrt(w));
    return {dLon * kRadiansPerDegree * primeVertical * std::cos(phi), dLat * kRadiansPerDegree * meridional};
}

namespace {

// The CRS's own name, or for one built from parameters (USGS DEM, some GeoTIFFs say "unnamed"),
// its UTM zone and datum.
std::string crsName(const OGRSpatialReference& srs) {
    const std::string name = srs.GetName() ? srs.GetName() : "";
    if (!name.empty() && name != "unnamed") return name;
    const char* datum = srs.GetAttrValue("DATUM");
    const std::string onDatum = datum ? std::string(" on datum ") + datum : std::string();
    int north = 0;
    if (const int zone = srs.GetUTMZone(&north)) return "UTM zone " + std::to_string(zone) + (north ? "N" : "S") + onDatum;
    return "unnamed CRS" + onDatum;
}

}  // namespace

core::Result<GeoGrid> readGeoGrid(GDALDataset& dataset, const std::string& name, std::vector<std::string>& warnings) {
    double gt[6];
    if (dataset.GetGeoTransform(gt) != CE_None) return GeoGrid{};
    char text[200];
    std::snprintf(text, sizeof text, "(%g, %g, %g, %g, %g, %g)", gt[0], gt[1], gt[2], gt[3], gt[4], gt[5]);
    if (gt[2] != 0.0 || gt[4] != 0.0)
        return rasterError(core::ErrorCode::UnsupportedFormat, name,
                           std::string("geotransform ") + text + " is rotated or sheared: only north-up grids are supported");
    if (!(gt[1] != 0.0 && gt[5] != 0.0 && std::isfinite(gt[1]) && std::isfinite(gt[5])))
        return rasterError(core::ErrorCode::FileCorrupt, name, std::string("geotransform ") + text + " has no spacing");
    const OGRSpatialReference* srs = dataset.GetSpatialRef();
    if (!srs) {
        warnings.push_back("heightmap '" + name + "': geotransform " + text +
                           " without a CRS is ignored (its units are unknown); --texel-size sets the spacing");
        return GeoGrid{};
    }
    GeoGrid grid;
    GeoReference geo;
    geo.crs = crsName(*srs);
    char* wkt = nullptr;
    srs->exportToWkt(&wkt);
    geo.wkt = wkt ? wkt : "";
    CPLFree(wkt);
    std::copy(gt, gt + 6, geo.transform.begin());
    grid.flipX = gt[1] < 0.0;
    grid.flipZ = gt[5] > 0.0;
    // The centre of the north-west texel, which is texel (0, 0) once the reader has flipped.
    const double column = grid.flipX ? dataset.GetRasterXSize() - 0.5 : 0.5;
    const double row = grid.flipZ ? dataset.GetRasterYSize() - 0.5 : 0.5;
    geo.origin = {gt[0] + column * gt[1], gt[3] + row * gt[5]};
    if (srs->IsGeographic()) {
        const double degrees = srs->GetAngularUnits() * 180.0 / 3.14159265358979323846;
        geo.geographic = true;
        geo.origin *= degrees;
        geo.latitude = (gt[3] + 0.5 * gt[5] * dataset.GetRasterYSize()) * degrees;
        if (!(std::abs(geo.latitude) < 89.0))
            return rasterError(core::ErrorCode::UnsupportedFormat, name,
                               "centre latitude " + std::to_string(geo.latitude) + " is too near a pole for a flat grid");
        geo.spacing = geographicSpacing(std::abs(gt[1]) * degrees, std::abs(gt[5]) * degrees, geo.latitude,
                                        srs->GetSemiMajor(), srs->GetInvFlattening());
    } else {
        geo.metresPerUnit = srs->GetLinearUnits();
        geo.spacing = glm::dvec2(std::abs(gt[1]), std::abs(gt[5])) * geo.metresPerUnit;
    }
    grid.geo = geo;
    return grid;
}

}  // namespace tessera::raster
