// GL test main: the context is made before any test runs; no context is a failure, not a skip.
#include "tests/gl/GlTestEnvironment.h"

#include <cstdio>
#include <optional>

#include <OpenImageIO/imageio.h>

#include "engine/gl/DebugOutput.h"
#include "engine/gl/HeadlessContext.h"
#include "tests/support/Scratch.h"

namespace tessera::test {
namespace {
std::optional<gl::HeadlessContext> gContext;
std::optional<render::ProgramCache> gPrograms;  // emptied before the context goes
}  // namespace

const gl::ContextInfo& contextInfo() { return gContext->info(); }

render::ProgramCache& programs() {
    if (!gPrograms) gPrograms.emplace();
    return *gPrograms;
}

core::Result<std::unique_ptr<TerrainRig>> terrainRig(const terrain::Heightmap& map, int patchTexels, int levels,
                                                     render::ProgramCache* cache, int textureLimit, std::int64_t heightBudget,
                                                     terrain::ErrorReference reference) {
    auto terrain = terrain::Terrain::create(map, patchTexels, levels, contextInfo().maxTessLevel, reference);
    if (!terrain) return terrain.error();
    auto rig = std::make_unique<TerrainRig>(TerrainRig{std::move(terrain).value(), {}});
    auto renderer = render::TerrainRenderer::create(rig->terrain, contextInfo().withTextureLimit(textureLimit), cache ? *cache : programs(),
                                                    heightBudget);
    if (!renderer) return renderer.error();
    rig->renderer = std::move(renderer).value();
    return rig;
}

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
    tessera::test::gPrograms.reset();
    tessera::test::gContext.reset();
    return status;
}
