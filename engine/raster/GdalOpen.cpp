#include "engine/raster/GdalOpen.h"

#include <algorithm>

#include <cpl_string.h>

namespace tessera::raster {

core::Result<GDALDatasetUniquePtr> openSource(const Source& source, std::string_view kind, ErrorCapture& errors) {
    registerGdal();
    const std::string prefix = std::string(kind) + " '" + source.name + "': ";
    GDALDatasetUniquePtr ds(GDALDataset::Open(source.gdalName.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY | GDAL_OF_VERBOSE_ERROR));
    const bool unanswered = std::any_of(errors.warnings.begin(), errors.warnings.end(),
                                        [](const std::string& w) { return w.find("HTTP") != std::string::npos; });
    if (!ds && source.network && unanswered)
        return core::makeError(core::ErrorCode::SourceUnreachable, prefix + "cannot be read: " + errors.all());
    if (!ds)
        return core::makeError(core::ErrorCode::FileCorrupt,
                               prefix + "not a readable image: " +
                                   (errors.failure.empty() ? "no GDAL raster driver recognises it" : errors.failure));
    char** files = ds->GetFileList();
    const core::Status access = checkFileList(files, source, accessPolicy());
    CSLDestroy(files);
    if (!access) return access.error();
    return ds;
}

}  // namespace tessera::raster
