// EGL display, config and context set-up.
#include "engine/gl/HeadlessContext.h"

#include <cstdlib>
#include <string>
#include <vector>

#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include "engine/gl/DebugOutput.h"
#include "engine/gl/DriverResidency.h"

namespace tessera::gl {

struct HeadlessContext::State {
    EGLDisplay display = EGL_NO_DISPLAY;
    EGLContext context = EGL_NO_CONTEXT;
    ContextInfo info;
    ~State() {
        if (display == EGL_NO_DISPLAY) return;
        eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        if (context != EGL_NO_CONTEXT) eglDestroyContext(display, context);
        keepDriversResident();
        eglTerminate(display);
    }
};

namespace {

core::Error unavailable(const std::string& reason) {
    return core::makeError(core::ErrorCode::ContextUnavailable,
                           "no OpenGL 4.5 core context with tessellation: " + reason);
}

std::string eglErrorText() {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "EGL error 0x%04x", eglGetError());
    return buffer;
}

// Surfaceless first (Mesa), then the first device (NVIDIA and Mesa both offer it), then default.
EGLDisplay openDisplay(std::string& platform) {
    const bool hasPlatforms = epoxy_has_egl_extension(EGL_NO_DISPLAY, "EGL_EXT_platform_base");
    if (hasPlatforms && epoxy_has_egl_extension(EGL_NO_DISPLAY, "EGL_MESA_platform_surfaceless")) {
        EGLDisplay d = eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
        if (d != EGL_NO_DISPLAY && eglInitialize(d, nullptr, nullptr)) {
            platform = "surfaceless";
            return d;
        }
    }
    if (hasPlatforms && epoxy_has_egl_extension(EGL_NO_DISPLAY, "EGL_EXT_platform_device")) {
        EGLDeviceEXT devices[8];
        EGLint count = 0;
        if (eglQueryDevicesEXT(8, devices, &count)) {
            for (EGLint i = 0; i < count; ++i) {
                EGLDisplay d = eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
                if (d != EGL_NO_DISPLAY && eglInitialize(d, nullptr, nullptr)) {
                    platform = "device " + std::to_string(i);
                    return d;
                }
            }
        }
    }
    EGLDisplay d = eglGetDisplay(EGL_DEFAULT_DISPLAY);
    if (d != EGL_NO_DISPLAY && eglInitialize(d, nullptr, nullptr)) {
        platform = "default";
        return d;
    }
    return EGL_NO_DISPLAY;
}

EGLContext makeContext(EGLDisplay display, EGLConfig config, int major, int minor, bool core, bool debug) {
    std::vector<EGLint> attribs{EGL_CONTEXT_MAJOR_VERSION, major, EGL_CONTEXT_MINOR_VERSION, minor};
    if (core) attribs.insert(attribs.end(), {EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT});
    if (debug) attribs.insert(attribs.end(), {EGL_CONTEXT_OPENGL_DEBUG, EGL_TRUE});
    attribs.push_back(EGL_NONE);
    return eglCreateContext(display, config, EGL_NO_CONTEXT, attribs.data());
}

// What the driver offers instead, for the error message: the version of its default context.
std::string bestOffered(EGLDisplay display, EGLConfig config) {
    EGLContext ctx = eglCreateContext(display, config, EGL_NO_CONTEXT, nullptr);
    if (ctx == EGL_NO_CONTEXT) return "no GL context at all (" + eglErrorText() + ")";
    std::string found = "nothing current";
    if (eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx)) {
        const auto* v = reinterpret_cast<const char*>(glGetString(GL_VERSION));
        const auto* r = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
        found = std::string("OpenGL ") + (v ? v : "?") + " on " + (r ? r : "?");
        eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    }
    eglDestroyContext(display, ctx);
    return found;
}

}  // namespace

HeadlessContext::HeadlessContext(std::unique_ptr<State> state) : mState(std::move(state)) {}
HeadlessContext::HeadlessContext(HeadlessContext&&) noexcept = default;
HeadlessContext& HeadlessContext::operator=(HeadlessContext&&) noexcept = default;
HeadlessContext::~HeadlessContext() = default;

const ContextInfo& HeadlessContext::info() const { return mState->info; }

core::Result<HeadlessContext> HeadlessContext::create(const ContextOptions& options) {
    auto state = std::make_unique<State>();
    std::string platform;
    state->display = openDisplay(platform);
    if (state->display == EGL_NO_DISPLAY) return unavailable("EGL found no display (" + eglErrorText() + ")");
    const char* vendor = eglQueryString(state->display, EGL_VENDOR);
    const std::string where = std::string("EGL ") + (vendor ? vendor : "?") + " on the " + platform + " platform";
    if (!eglBindAPI(EGL_OPENGL_API)) return unavailable(where + " has no desktop OpenGL API");

    EGLConfig config = EGL_NO_CONFIG_KHR;
    if (!epoxy_has_egl_extension(state->display, "EGL_KHR_no_config_context")) {
        const EGLint want[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
        EGLint count = 0;
        if (!eglChooseConfig(state->display, want, &config, 1, &count) || count == 0)
            return unavailable(where + " has no config that renders OpenGL");
    }
    state->context = makeContext(state->display, config, 4, 5, true, options.debug);
    if (state->context == EGL_NO_CONTEXT)
        return unavailable(where + " refused a 4.5 core context; it offers " + bestOffered(state->display, config));
    if (!eglMakeCurrent(state->display, EGL_NO_SURFACE, EGL_NO_SURFACE, state->context))
        return unavailable(where + " cannot make a context current without a surface (" + eglErrorText() + ")");

    state->info = ContextInfo::query();
    if (epoxy_gl_version() < 45 || state->info.maxTessLevel < 1)
        return unavailable(where + " made " + state->info.version + " on " + state->info.renderer);
    if (options.debug) {
        enableDebugOutput();
        state->info.debugOutput = true;
    }
    return HeadlessContext(std::move(state));
}

}  // namespace tessera::gl
