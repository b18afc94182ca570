// GL test main: the context is made before any test runs; no context is a failure, not a skip.
#include "tests/gl/GlTestEnvironment.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iterator>
#include <optional>
#include <thread>

#include <OpenImageIO/imageio.h>

#include "engine/gl/DebugOutput.h"
#include "engine/gl/HeadlessContext.h"
#include "tests/support/Scratch.h"

namespace tessera::test {
namespace {
std::optional<gl::HeadlessContext> gContext;

#if defined(__SANITIZE_ADDRESS__)
// LeakSanitizer stops every thread at exit; one still winding down (the driver's, after the
// context is gone) crashed its tracer now and then under ctest (signal 11, after all tests had
// passed). So main returns once it is the only thread, or after a second.
void awaitOtherThreadsEnding() {
    const auto threads = [] {
        std::error_code ec;
        return std::distance(std::filesystem::directory_iterator("/proc/self/task", ec), {});
    };
    for (int i = 0; i < 100 && threads() > 1; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
}
#endif
}  // namespace

const gl::ContextInfo& contextInfo() { return gContext->info(); }

void GlTest::SetUp() { gl::resetDebugErrorCount(); }
void GlTest::TearDown() { EXPECT_EQ(gl::debugErrorCount(), 0) << "GL errors were reported (see stderr)"; }

}  // namespace tessera::test

namespace tessera::terrain {
void PrintTo(Spacing spacing, std::ostream* os) { *os << spacingName(spacing); }
}  // namespace tessera::terrain

int main(int argc, char** argv) {
    ::testing::InitGoogleTest(&argc, argv);
    tessera::test::installScratchListener();
    // OpenImageIO without its worker pool: every read is native (the conversions are ours), so its
    // threads would only idle, and they are more threads for LeakSanitizer to stop at exit.
    OIIO::attribute("threads", 1);
    auto context = tessera::gl::HeadlessContext::create({true});
    if (!context) {
        std::fprintf(stderr, "%s\n", context.error().message.c_str());
        return 3;
    }
    tessera::test::gContext.emplace(std::move(context).value());
    const int status = RUN_ALL_TESTS();
    tessera::test::gContext.reset();
#if defined(__SANITIZE_ADDRESS__)
    tessera::test::awaitOtherThreadsEnding();
#endif
    return status;
}
