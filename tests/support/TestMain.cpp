// main() for the test binaries that need no GL context: GoogleTest with per-test scratch directories.
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include "tests/support/Scratch.h"

int main(int argc, char** argv) {
    ::testing::InitGoogleTest(&argc, argv);
    tessera::test::installScratchListener();
    // OpenImageIO without its worker pool: every read is native (the conversions are ours), so its
    // threads would only idle, and they are more threads for LeakSanitizer to stop at exit.
    OIIO::attribute("threads", 1);
    return RUN_ALL_TESTS();
}
