// A matrix stack (the lecture's): each transform post-multiplies the top, so top is the product of
// all below it. In double: objects compose to any distance from the origin without losing their shape.
#pragma once

#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace tessera::math {

class MatrixStack {
public:
    MatrixStack() : mStack{glm::dmat4(1.0)} {}

    /// Saves a copy of the top.
    void push() { mStack.push_back(mStack.back()); }
    /// Restores the top saved by the matching push(); popping the last entry is a programming error.
    void pop();
    void translate(const glm::dvec3& offset);
    /// Rotation by angle radians about axis (need not be unit length, must not be zero).
    void rotate(double angle, const glm::dvec3& axis);
    void scale(const glm::dvec3& factors);
    void multiply(const glm::dmat4& m) { mStack.back() = mStack.back() * m; }

    const glm::dmat4& top() const { return mStack.back(); }
    std::size_t depth() const { return mStack.size(); }

private:
    std::vector<glm::dmat4> mStack;
};

}  // namespace tessera::math
