// A matrix stack: each transform post-multiplies the top, so top is the product of all below it.
#pragma once

#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace tessera::math {

class MatrixStack {
public:
    MatrixStack() : mStack{glm::mat4(1.0f)} {}

    /// Saves a copy of the top.
    void push() { mStack.push_back(mStack.back()); }
    /// Restores the top saved by the matching push(); popping the last entry is a programming error.
    void pop();
    void translate(const glm::vec3& offset);
    /// Rotation by angle radians about axis (need not be unit length, must not be zero).
    void rotate(float angle, const glm::vec3& axis);
    void scale(const glm::vec3& factors);
    void multiply(const glm::mat4& m) { mStack.back() = mStack.back() * m; }

    const glm::mat4& top() const { return mStack.back(); }
    std::size_t depth() const { return mStack.size(); }

private:
    std::vector<glm::mat4> mStack;
};

}  // namespace tessera::math
