// Error codes for bad input, one list so tests can assert on the item rather than on prose.
#pragma once

#include <string>
#include <string_view>

namespace tessera::core {

// X(name, exitStatus): 2 for bad input (usage, files, values), 3 for no usable GL context.
#define TESSERA_ERRORS(X)         \
    X(Usage, 2)                   \
    X(FileUnreadable, 2)          \
    X(FileCorrupt, 2)             \
    X(ImageTooSmall, 2)           \
    X(ImageTooLarge, 2)           \
    X(NonFiniteSample, 2)         \
    X(NoDataSample, 2)            \
    X(UnsupportedFormat, 2)       \
    X(InvalidCamera, 2)           \
    X(InvalidValue, 2)            \
    X(OutputFailed, 2)            \
    X(AccessRefused, 2)           \
    X(SourceUnreachable, 2)       \
    X(ShaderFailed, 3)            \
    X(ContextUnavailable, 3)

enum class ErrorCode {
#define TESSERA_ERROR_ENUM(name, status) name,
    TESSERA_ERRORS(TESSERA_ERROR_ENUM)
#undef TESSERA_ERROR_ENUM
};

/// The code's name, e.g. "FileCorrupt".
std::string_view errorName(ErrorCode code);
/// The process exit status a command returns for this code.
int exitStatus(ErrorCode code);

struct Error {
    ErrorCode code;
    std::string message;
};

}  // namespace tessera::core
