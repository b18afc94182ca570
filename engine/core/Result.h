// A value or an Error: the return type of everything that reads user input.
#pragma once

#include <utility>
#include <variant>

#include "engine/core/Check.h"
#include "engine/core/Error.h"

namespace tessera::core {

template <class T>
class [[nodiscard]] Result {
public:
    Result(T value) : mData(std::move(value)) {}
    Result(Error error) : mData(std::move(error)) {}

    bool ok() const { return mData.index() == 0; }
    explicit operator bool() const { return ok(); }

    /// The value; calling it on an error is a programming error.
    T& value() & {
        TESSERA_CHECK(ok(), "Result::value(): holds error: %s", std::get<1>(mData).message.c_str());
        return std::get<0>(mData);
    }
    const T& value() const& {
        TESSERA_CHECK(ok(), "Result::value(): holds error: %s", std::get<1>(mData).message.c_str());
        return std::get<0>(mData);
    }
    T&& value() && {
        TESSERA_CHECK(ok(), "Result::value(): holds error: %s", std::get<1>(mData).message.c_str());
        return std::get<0>(std::move(mData));
    }
    const Error& error() const {
        TESSERA_CHECK(!ok(), "Result::error(): holds a value");
        return std::get<1>(mData);
    }

private:
    std::variant<T, Error> mData;
};

/// Result of an operation with no value.
struct Ok {};
using Status = Result<Ok>;

inline Error makeError(ErrorCode code, std::string message) { return Error{code, std::move(message)}; }

}  // namespace tessera::core
