// main() for the test binaries that need no GL context: GoogleTest with per-test scratch directories.
#include <gtest/gtest.h>

#include "tests/support/Scratch.h"

int main(int argc, char** argv) {
    ::testing::InitGoogleTest(&argc, argv);
    tessera::test::installScratchListener();
    return RUN_ALL_TESTS();
}
