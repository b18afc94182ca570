// A GLFW window with an OpenGL 4.5 core context (GL functions through libepoxy), for `tessera fly`.
#pragma once

#include <string>

#include "engine/core/Result.h"
#include "engine/gl/ContextInfo.h"

struct GLFWwindow;

namespace tessera::gl {

struct WindowOptions {
    int width = 1280;
    int height = 720;
    std::string title = "Tessera";
    bool debug = false;  // debug context with the KHR_debug callback installed
    int samples = 4;     // MSAA samples of the default framebuffer
};

class Window {
public:
    /// Opens the window and makes its context current. With no display, or no 4.5 core context,
    /// ContextUnavailable says so and points at xvfb-run and the headless commands.
    static core::Result<Window> create(const WindowOptions& options);

    Window(Window&& other) noexcept;
    Window& operator=(Window&& other) noexcept;
    Window(const Window&) = delete;
    Window& operator=(const Window&) = delete;
    ~Window();

    GLFWwindow* handle() const { return mWindow; }
    const ContextInfo& info() const { return mInfo; }
    bool shouldClose() const;
    void swapBuffers() const;
    /// Framebuffer size in pixels (differs from the window size on high-DPI screens).
    void framebufferSize(int& width, int& height) const;

private:
    Window() = default;
    GLFWwindow* mWindow = nullptr;
    ContextInfo mInfo;
};

}  // namespace tessera::gl
