// One headless debug context for the whole GL test binary, and a fixture that fails a test on any
// GL error the KHR_debug callback reports.
#pragma once

#include <gtest/gtest.h>

#include "engine/gl/ContextInfo.h"
#include "engine/terrain/TessLevels.h"

namespace tessera::test {

const gl::ContextInfo& contextInfo();

class GlTest : public ::testing::Test {
protected:
    void SetUp() override;
    void TearDown() override;
};

}  // namespace tessera::test

namespace tessera::terrain {
/// Test names show the spacing, not its bytes.
void PrintTo(Spacing spacing, std::ostream* os);
}  // namespace tessera::terrain
