// The driver's GL_PRIMITIVES_GENERATED for single quad patches equals PrimitiveCount's prediction
// exactly, over a sweep of random level sets (uniform, non-uniform, fractional, near-integer,
// zero, negative, NaN, infinite and above the maximum) in all three spacing modes.
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <sstream>

#include <gtest/gtest.h>

#include "engine/gl/OffscreenTarget.h"
#include "engine/gl/Program.h"
#include "engine/terrain/PrimitiveCount.h"
#include "tests/gl/GlTestEnvironment.h"

using namespace tessera;
using terrain::QuadLevels;
using terrain::Spacing;

namespace {

// Levels drawn from several families so every rule of the count is exercised.
float randomLevel(std::mt19937& rng, float maxLevel) {
    std::uniform_int_distribution<int> family(0, 99);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    const int f = family(rng);
    if (f < 30) return 1.0f + unit(rng) * 7.0f;                       // small fractional
    if (f < 50) return unit(rng) * (maxLevel + 4.0f);                  // anywhere, a little above max
    if (f < 70) {                                                      // on and just around integers
        const float base = std::floor(1.0f + unit(rng) * (maxLevel - 1.0f));
        const float nudges[] = {0.0f, 1.0f / 131072.0f, 1.0f / 65536.0f, -1.0f / 65536.0f, 1e-6f, 0.5f};
        return base + nudges[std::uniform_int_distribution<int>(0, 5)(rng)];
    }
    if (f < 80) return 1.0f;
    if (f < 84) return 0.0f;
    if (f < 88) return -unit(rng) * 3.0f;
    if (f < 91) return std::numeric_limits<float>::quiet_NaN();
    if (f < 94) return std::numeric_limits<float>::infinity();
    if (f < 97) return maxLevel + 1.0f + unit(rng) * 100.0f;
    return unit(rng);  // in (0, 1)
}

QuadLevels randomQuad(std::mt19937& rng, float maxLevel) {
    QuadLevels q;
    if (std::uniform_int_distribution<int>(0, 4)(rng) == 0) {  // uniform sets too
        const float l = randomLevel(rng, maxLevel);
        q.outer = {l, l, l, l};
        q.inner = {l, l};
        return q;
    }
    for (float& o : q.outer) o = randomLevel(rng, maxLevel);
    for (float& i : q.inner) i = randomLevel(rng, maxLevel);
    return q;
}

std::string describe(const QuadLevels& q) {
    std::ostringstream s;
    s.precision(9);
    s << "outer " << q.outer[0] << "," << q.outer[1] << "," << q.outer[2] << "," << q.outer[3] << " inner "
      << q.inner[0] << "," << q.inner[1];
    return s.str();
}

class PrimitiveCountGLTest : public test::GlTest, public ::testing::WithParamInterface<Spacing> {};

}  // namespace

TEST_P(PrimitiveCountGLTest, DriverCountEqualsPredictionForEveryLevelSet) {
    const Spacing spacing = GetParam();
    const int maxLevel = test::contextInfo().maxTessLevel;
    auto program = gl::Program::build(
        {"levels test " + std::string(terrain::spacingName(spacing)), "terrain/levels.glsl",
         {"SPACING " + std::string(terrain::spacingName(spacing)) + "_spacing"},
         {gl::Stage::Vertex, gl::Stage::TessControl, gl::Stage::TessEvaluation, gl::Stage::Fragment}, {}});
    ASSERT_TRUE(program) << program.error().message;

    // 700 per spacing (2,100 in all), fixed seed per spacing so a failure reproduces.
    constexpr int kSets = 700;
    std::mt19937 rng(1234u + static_cast<unsigned>(spacing));
    std::vector<QuadLevels> sets;
    for (int i = 0; i < kSets; ++i) sets.push_back(randomQuad(rng, static_cast<float>(maxLevel)));
    std::vector<float> raw;
    for (const QuadLevels& q : sets) {
        raw.insert(raw.end(), q.outer.begin(), q.outer.end());
        raw.insert(raw.end(), q.inner.begin(), q.inner.end());
    }
    gl::Buffer levels = gl::Buffer::create("sweep levels");
    glNamedBufferStorage(levels.id(), static_cast<GLsizeiptr>(raw.size() * sizeof(float)), raw.data(), 0);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, levels.id());
    gl::VertexArray vao = gl::VertexArray::create("sweep");

    // One query per patch; the rasterizer is off, only the tessellator's output is counted (a
    // framebuffer must still be complete: the surfaceless context has no default one).
    auto target = gl::OffscreenTarget::create(4, 4, 0);
    ASSERT_TRUE(target);
    target.value().bind();
    std::vector<gl::Query> queries;
    glEnable(GL_RASTERIZER_DISCARD);
    glUseProgram(program.value().id());
    glBindVertexArray(vao.id());
    glPatchParameteri(GL_PATCH_VERTICES, 1);
    for (int i = 0; i < kSets; ++i) {
        queries.push_back(gl::Query::create("", GL_PRIMITIVES_GENERATED));
        program.value().set("u_firstPatch", i);
        glBeginQuery(GL_PRIMITIVES_GENERATED, queries.back().id());
        glDrawArrays(GL_PATCHES, 0, 1);
        glEndQuery(GL_PRIMITIVES_GENERATED);
    }
    glDisable(GL_RASTERIZER_DISCARD);
    glBindVertexArray(0);
    glUseProgram(0);

    int mismatches = 0, discarded = 0, large = 0;
    for (int i = 0; i < kSets; ++i) {
        GLint64 measured = 0;
        glGetQueryObjecti64v(queries[static_cast<std::size_t>(i)].id(), GL_QUERY_RESULT, &measured);
        const std::int64_t predicted = terrain::predictQuadTriangles(sets[static_cast<std::size_t>(i)], spacing, maxLevel);
        discarded += measured == 0;
        large += measured > 2000;
        if (measured != predicted && ++mismatches <= 20)
            ADD_FAILURE() << "set " << i << " (" << describe(sets[static_cast<std::size_t>(i)])
                          << "): driver " << measured << ", predicted " << predicted;
    }
    EXPECT_EQ(mismatches, 0);
    // The sweep really covers both ends: culled patches and dense ones.
    EXPECT_GT(discarded, kSets / 20);
    EXPECT_GT(large, kSets / 20);
}

INSTANTIATE_TEST_SUITE_P(AllSpacings, PrimitiveCountGLTest,
                         ::testing::Values(Spacing::Equal, Spacing::FractionalEven, Spacing::FractionalOdd),
                         [](const auto& info) { return std::string(terrain::spacingName(info.param)); });
