// A headless OpenGL 4.5 core context through EGL: Mesa's surfaceless platform or the device
// platform (NVIDIA), whichever the driver offers; GL entry points through libepoxy.
#pragma once

#include <memory>

#include "engine/core/Result.h"
#include "engine/gl/ContextInfo.h"

namespace tessera::gl {

struct ContextOptions {
    bool debug = false;  // a debug context with the KHR_debug callback installed
};

class HeadlessContext {
public:
    /// Makes the context current on this thread. ContextUnavailable names what EGL offered when no
    /// 4.5 core context with tessellation can be made.
    static core::Result<HeadlessContext> create(const ContextOptions& options);

    HeadlessContext(HeadlessContext&&) noexcept;
    HeadlessContext& operator=(HeadlessContext&&) noexcept;
    ~HeadlessContext();

    const ContextInfo& info() const;

private:
    struct State;
    explicit HeadlessContext(std::unique_ptr<State> state);
    std::unique_ptr<State> mState;
};

}  // namespace tessera::gl
