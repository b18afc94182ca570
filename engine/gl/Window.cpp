// GLFW window and context creation.
#include "engine/gl/Window.h"

#include "engine/gl/DriverResidency.h"

#include <utility>

#include <epoxy/gl.h>
#include <GLFW/glfw3.h>

#include "engine/gl/DebugOutput.h"

namespace tessera::gl {
namespace {

std::string gLastGlfwError;

void onGlfwError(int, const char* description) { gLastGlfwError = description ? description : "unknown"; }

core::Error unavailable(const std::string& reason) {
    return core::makeError(core::ErrorCode::ContextUnavailable,
                           "cannot open a window: " + reason +
                               "; without a display run it under xvfb-run, or use the headless commands (tessera render)");
}

}  // namespace

core::Result<Window> Window::create(const WindowOptions& options) {
    glfwSetErrorCallback(onGlfwError);
    if (!glfwInit()) return unavailable("GLFW found no display (" + gLastGlfwError + ")");
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_OPENGL_DEBUG_CONTEXT, options.debug ? GLFW_TRUE : GLFW_FALSE);
    glfwWindowHint(GLFW_SAMPLES, options.samples);
    GLFWwindow* w = glfwCreateWindow(options.width, options.height, options.title.c_str(), nullptr, nullptr);
    if (!w) {
        glfwTerminate();
        return unavailable("no OpenGL 4.5 core context (" + gLastGlfwError + ")");
    }
    glfwMakeContextCurrent(w);
    glfwSwapInterval(1);
    Window window;
    window.mWindow = w;
    window.mInfo = ContextInfo::query();
    if (window.mInfo.maxTessLevel < 1) return unavailable("the context has no tessellation: " + window.mInfo.version);
    if (options.debug) {
        enableDebugOutput();
        window.mInfo.debugOutput = true;
    }
    return window;
}

Window::Window(Window&& other) noexcept
    : mWindow(std::exchange(other.mWindow, nullptr)), mInfo(std::move(other.mInfo)) {}

Window& Window::operator=(Window&& other) noexcept {
    std::swap(mWindow, other.mWindow);
    std::swap(mInfo, other.mInfo);
    return *this;
}

Window::~Window() {
    if (!mWindow) return;
    glfwDestroyWindow(mWindow);
    keepDriversResident();
    glfwTerminate();
}

bool Window::shouldClose() const { return glfwWindowShouldClose(mWindow); }
void Window::swapBuffers() const { glfwSwapBuffers(mWindow); }
void Window::framebufferSize(int& width, int& height) const { glfwGetFramebufferSize(mWindow, &width, &height); }

}  // namespace tessera::gl
