// Names and exit statuses of the error list.
#include "engine/core/Error.h"

namespace tessera::core {

std::string_view errorName(ErrorCode code) {
    switch (code) {
#define TESSERA_ERROR_NAME(name, status) \
    case ErrorCode::name:                \
        return #name;
        TESSERA_ERRORS(TESSERA_ERROR_NAME)
#undef TESSERA_ERROR_NAME
    }
    return "Unknown";
}

int exitStatus(ErrorCode code) {
    switch (code) {
#define TESSERA_ERROR_STATUS(name, status) \
    case ErrorCode::name:                  \
        return status;
        TESSERA_ERRORS(TESSERA_ERROR_STATUS)
#undef TESSERA_ERROR_STATUS
    }
    return 1;
}

}  // namespace tessera::core
