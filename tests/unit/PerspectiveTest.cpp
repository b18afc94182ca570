// The lecture's perspective matrix: element form, near/far mapping, equality with glm.
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "engine/math/Perspective.h"

using tessera::math::perspective;

namespace {

glm::vec3 ndc(const glm::mat4& m, const glm::vec3& p) {
    const glm::vec4 c = m * glm::vec4(p, 1.0f);
    return glm::vec3(c) / c.w;
}

}  // namespace

TEST(PerspectiveTest, MatchesTheLectureFormElementByElement) {
    const float a = glm::radians(60.0f), ar = 1.5f, n = 0.5f, f = 200.0f;
    const glm::mat4 m = perspective(a, ar, n, f);
    // glm is column-major: m[col][row]; the lecture writes rows.
    EXPECT_FLOAT_EQ(m[0][0], 1.0f / (ar * std::tan(a / 2)));
    EXPECT_FLOAT_EQ(m[1][1], 1.0f / std::tan(a / 2));
    EXPECT_FLOAT_EQ(m[2][2], (-n - f) / (n - f));
    EXPECT_FLOAT_EQ(m[3][2], 2 * f * n / (n - f));
    EXPECT_EQ(m[2][3], 1.0f);
    for (int col = 0; col < 4; ++col) {
        for (int row = 0; row < 4; ++row) {
            const bool used = (col == row && col < 3) || (col == 3 && row == 2) || (col == 2 && row == 3);
            if (!used) {
                EXPECT_EQ(m[col][row], 0.0f) << "col " << col << " row " << row;
            }
        }
    }
}

TEST(PerspectiveTest, NearMapsToMinusOneFarToPlusOne) {
    const float n = 0.1f, f = 1000.0f;
    const glm::mat4 m = perspective(glm::radians(45.0f), 16.0f / 9.0f, n, f);
    // 1e-6 relative: the division by w costs a few float ulps.
    EXPECT_NEAR(ndc(m, {0, 0, n}).z, -1.0f, 1e-6f);
    EXPECT_NEAR(ndc(m, {0, 0, f}).z, 1.0f, 1e-5f);
    EXPECT_NEAR(ndc(m, {3, -2, n}).z, -1.0f, 1e-6f);
    // Depth grows monotonically between the planes.
    EXPECT_LT(ndc(m, {0, 0, 1.0f}).z, ndc(m, {0, 0, 2.0f}).z);
}

TEST(PerspectiveTest, FieldOfViewEdgesMapToUnitNdc) {
    const float a = glm::radians(70.0f), ar = 2.0f;
    const glm::mat4 m = perspective(a, ar, 0.1f, 100.0f);
    const float z = 10.0f, y = z * std::tan(a / 2), x = y * ar;
    EXPECT_NEAR(ndc(m, {0, y, z}).y, 1.0f, 1e-6f);
    EXPECT_NEAR(ndc(m, {x, 0, z}).x, 1.0f, 1e-6f);
    EXPECT_NEAR(ndc(m, {-x, -y, z}).x, -1.0f, 1e-6f);
}

TEST(PerspectiveTest, EqualsGlmPerspectiveLhNo) {
    for (float fov : {10.0f, 45.0f, 90.0f, 150.0f}) {
        for (float ar : {0.25f, 1.0f, 1.777f}) {
            const glm::mat4 ours = perspective(glm::radians(fov), ar, 0.3f, 5000.0f);
            const glm::mat4 theirs = glm::perspectiveLH_NO(glm::radians(fov), ar, 0.3f, 5000.0f);
            for (int c = 0; c < 4; ++c)
                for (int r = 0; r < 4; ++r)
                    // Same expressions up to sign arrangement: at most one float rounding apart.
                    EXPECT_NEAR(ours[c][r], theirs[c][r], std::fabs(theirs[c][r]) * 1.2e-7f)
                        << "fov " << fov << " ar " << ar << " [" << c << "][" << r << "]";
        }
    }
}

TEST(PerspectiveTest, NormalMatrixIsInverseTransposeUnderNonUniformScale) {
    const glm::mat4 model = glm::scale(glm::mat4(1.0f), {2.0f, 1.0f, 0.5f});
    const glm::mat3 n = tessera::math::normalMatrix(model);
    // A plane x + z = 0 has normal (1,0,1); after scaling, the plane's normal is (1/2, 0, 2).
    const glm::vec3 transformed = n * glm::vec3(1, 0, 1);
    EXPECT_FLOAT_EQ(transformed.x, 0.5f);
    EXPECT_FLOAT_EQ(transformed.z, 2.0f);
}
