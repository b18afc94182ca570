// Matrix stack operations.
#include "engine/math/MatrixStack.h"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "engine/core/Check.h"

namespace tessera::math {

void MatrixStack::pop() {
    TESSERA_CHECK(mStack.size() > 1, "MatrixStack::pop(): stack has only the base entry");
    mStack.pop_back();
}

void MatrixStack::translate(const glm::dvec3& offset) { multiply(glm::translate(glm::dmat4(1.0), offset)); }

void MatrixStack::rotate(double angle, const glm::dvec3& axis) {
    TESSERA_CHECK(glm::length(axis) > 0.0, "MatrixStack::rotate(): zero axis");
    multiply(glm::rotate(glm::dmat4(1.0), angle, glm::normalize(axis)));
}

void MatrixStack::scale(const glm::dvec3& factors) { multiply(glm::scale(glm::dmat4(1.0), factors)); }

}  // namespace tessera::math
