// Matrix stack against hand-multiplied matrices, including the two-level nested example.
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "engine/math/MatrixStack.h"

using tessera::math::MatrixStack;

namespace {

void expectNear(const glm::dmat4& a, const glm::dmat4& b) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) EXPECT_NEAR(a[c][r], b[c][r], 1e-12) << "[" << c << "][" << r << "]";
}

}  // namespace

TEST(MatrixStackTest, StartsAtIdentity) {
    MatrixStack s;
    EXPECT_EQ(s.top(), glm::dmat4(1.0));
    EXPECT_EQ(s.depth(), 1u);
}

TEST(MatrixStackTest, TransformsPostMultiplyTheTop) {
    MatrixStack s;
    s.translate({1, 2, 3});
    s.rotate(glm::radians(90.0), {0, 1, 0});
    s.scale({2, 2, 2});
    const glm::dmat4 t = glm::translate(glm::dmat4(1), {1, 2, 3});
    const glm::dmat4 r = glm::rotate(glm::dmat4(1), glm::radians(90.0), {0, 1, 0});
    const glm::dmat4 sc = glm::scale(glm::dmat4(1), {2, 2, 2});
    expectNear(s.top(), t * r * sc);
    // A point at +x is scaled, rotated to -z, then moved.
    const glm::dvec4 p = s.top() * glm::dvec4(1, 0, 0, 1);
    EXPECT_NEAR(p.x, 1.0, 1e-12);
    EXPECT_NEAR(p.z, 3.0 - 2.0, 1e-12);
}

TEST(MatrixStackTest, TwoLevelNestedExample) {
    // A body at T1 R1; its arm at T2 R2 relative to it; a hand at T3 relative to the arm.
    // The hand's matrix is T1 R1 T2 R2 T3; after popping back, the sibling sees T1 R1 T4.
    const glm::dmat4 t1 = glm::translate(glm::dmat4(1), {5, 0, 0});
    const glm::dmat4 r1 = glm::rotate(glm::dmat4(1), glm::radians(30.0), {0, 0, 1});
    const glm::dmat4 t2 = glm::translate(glm::dmat4(1), {0, 2, 0});
    const glm::dmat4 r2 = glm::rotate(glm::dmat4(1), glm::radians(-45.0), {1, 0, 0});
    const glm::dmat4 t3 = glm::translate(glm::dmat4(1), {0, 0, 1});
    const glm::dmat4 t4 = glm::translate(glm::dmat4(1), {-1, 0, 0});

    MatrixStack s;
    s.translate({5, 0, 0});
    s.rotate(glm::radians(30.0), {0, 0, 1});
    s.push();
    s.translate({0, 2, 0});
    s.rotate(glm::radians(-45.0), {1, 0, 0});
    s.push();
    s.translate({0, 0, 1});
    expectNear(s.top(), t1 * r1 * t2 * r2 * t3);
    EXPECT_EQ(s.depth(), 3u);
    s.pop();
    expectNear(s.top(), t1 * r1 * t2 * r2);
    s.pop();
    s.translate({-1, 0, 0});
    expectNear(s.top(), t1 * r1 * t4);
}

TEST(MatrixStackDeathTest, PoppingTheBaseAborts) {
    MatrixStack s;
    EXPECT_DEATH(s.pop(), "MatrixStack::pop\\(\\): stack has only the base entry");
}
