// GDAL's messages during one call, kept instead of printed (GDAL's handler stack is per thread).
#pragma once

#include <string>
#include <vector>

#include <cpl_error.h>

namespace tessera::raster {

class ErrorCapture {
public:
    ErrorCapture() {
        CPLErrorReset();
        CPLPushErrorHandlerEx(&handle, this);
    }
    ~ErrorCapture() { CPLPopErrorHandler(); }
    ErrorCapture(const ErrorCapture&) = delete;
    ErrorCapture& operator=(const ErrorCapture&) = delete;

    std::string failure;  // the first failure's words
    std::vector<std::string> warnings;

    /// The warnings, then the failure, "; " between: what a network read said on its way to failing.
    std::string all() const {
        std::string text;
        for (const std::string& w : warnings) text += w + "; ";
        return text + (failure.empty() ? "no answer" : failure);
    }

private:
    static void CPL_STDCALL handle(CPLErr level, CPLErrorNum, const char* message) {
        auto* self = static_cast<ErrorCapture*>(CPLGetErrorHandlerUserData());
        const std::string text = message ? message : "";
        if ((level == CE_Failure || level == CE_Fatal) && self->failure.empty()) self->failure = text;
        if (level == CE_Warning) self->warnings.push_back(text);
    }
};

}  // namespace tessera::raster
