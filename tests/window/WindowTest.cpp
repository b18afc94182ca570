// The GLFW window context, run under Xvfb by ctest; and its refusal without a display.
#include <cstdlib>
#include <string>

#include <epoxy/gl.h>
#include <gtest/gtest.h>

#include "engine/gl/Window.h"

using namespace tessera;

TEST(WindowTest, OpensA45CoreContextAndPresentsAClearedFrame) {
    auto window = gl::Window::create({64, 48, "window test", true, 0});
    ASSERT_TRUE(window) << window.error().message;
    EXPECT_GE(window.value().info().maxTessLevel, 64);
    EXPECT_GE(epoxy_gl_version(), 45);
    glClearColor(1.0f, 0.5f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    unsigned char pixel[4] = {};
    glReadPixels(10, 10, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel);
    EXPECT_EQ(pixel[0], 255);
    EXPECT_EQ(pixel[1], 128);
    EXPECT_EQ(pixel[2], 0);
    window.value().swapBuffers();
    int w = 0, h = 0;
    window.value().framebufferSize(w, h);
    EXPECT_EQ(w, 64);
    EXPECT_EQ(h, 48);
}

TEST(WindowTest, WithoutADisplayTheErrorPointsAtXvfbRun) {
    const std::string display = std::getenv("DISPLAY") ? std::getenv("DISPLAY") : "";
    unsetenv("DISPLAY");
    unsetenv("WAYLAND_DISPLAY");
    auto window = gl::Window::create({64, 48, "no display", false, 0});
    if (!display.empty()) setenv("DISPLAY", display.c_str(), 1);
    ASSERT_FALSE(window);
    EXPECT_EQ(window.error().code, core::ErrorCode::ContextUnavailable);
    EXPECT_NE(window.error().message.find("xvfb-run"), std::string::npos) << window.error().message;
}
