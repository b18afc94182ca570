// Each test's own scratch directory, so cases that ctest runs side by side (and two builds run at
// once) never share a path: <build>/tests/scratch/<Suite.Test>-<pid>, made on first use, removed
// when the test passes and kept, with its path printed, when it fails.
#pragma once

#include <filesystem>
#include <string_view>

namespace tessera::test {

/// The running test's scratch directory (created on the first call in each test).
const std::filesystem::path& scratchDir();
/// A failure artefact in the scratch directory named by the full test name and `what`, e.g.
/// "<scratch>/AllSpacings-CommonEdgeGLTest.NoBackground-1.frame0.png" for artefact("frame0.png").
std::filesystem::path artefact(std::string_view what);
/// Registers the listener that removes or keeps each test's directory; call after InitGoogleTest.
void installScratchListener();

}  // namespace tessera::test
