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

void MatrixStack::translate(const glm::vec3& offset) { multiply(glm::translate(glm::mat4(1.0f), offset)); }

void MatrixStack::rotate(float angle, const glm::vec3& axis) {
    TESSERA_CHECK(glm::length(axis) > 0.0f, "MatrixStack::rotate(): zero axis");
    multiply(glm::rotate(glm::mat4(1.0f), angle, glm::normalize(axis)));
}

void MatrixStack::scale(const glm::vec3& factors) { multiply(glm::scale(glm::mat4(1.0f), factors)); }

}  // namespace tessera::math
