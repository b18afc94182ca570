// Scene node world transforms: the ordered product of the ancestors' local transforms.
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "engine/math/MatrixStack.h"
#include "engine/math/SceneNode.h"

using tessera::math::SceneNode;

TEST(SceneNodeTest, WorldIsOrderedProductOfAncestors) {
    const glm::mat4 a = glm::translate(glm::mat4(1), {5, 0, 0});
    const glm::mat4 b = glm::rotate(glm::mat4(1), glm::radians(90.0f), {0, 1, 0});
    const glm::mat4 c = glm::scale(glm::mat4(1), {1, 3, 1});
    SceneNode root("root", a);
    SceneNode& child = root.addChild("child", b);
    SceneNode& grandchild = child.addChild("grandchild", c);
    EXPECT_EQ(root.worldTransform(), a);
    EXPECT_EQ(child.worldTransform(), a * b);
    EXPECT_EQ(grandchild.worldTransform(), a * b * c);
    // The order matters: b * a would put the child elsewhere.
    const glm::vec4 p = child.worldTransform() * glm::vec4(1, 0, 0, 1);
    EXPECT_NEAR(p.x, 5.0f, 1e-5f);
    EXPECT_NEAR(p.z, -1.0f, 1e-5f);
    EXPECT_EQ(grandchild.parent(), &child);
}

TEST(SceneNodeTest, MatchesTheMatrixStackForTheNestedExample) {
    SceneNode body("body", glm::rotate(glm::translate(glm::mat4(1), {5, 0, 0}), glm::radians(30.0f), {0, 0, 1}));
    SceneNode& arm = body.addChild("arm", glm::rotate(glm::translate(glm::mat4(1), {0, 2, 0}), glm::radians(-45.0f),
                                                      {1, 0, 0}));
    SceneNode& hand = arm.addChild("hand", glm::translate(glm::mat4(1), {0, 0, 1}));

    tessera::math::MatrixStack s;
    s.translate({5, 0, 0});
    s.rotate(glm::radians(30.0f), {0, 0, 1});
    s.push();
    s.translate({0, 2, 0});
    s.rotate(glm::radians(-45.0f), {1, 0, 0});
    s.translate({0, 0, 1});
    const glm::mat4 w = hand.worldTransform();
    for (int col = 0; col < 4; ++col)
        for (int row = 0; row < 4; ++row) EXPECT_NEAR(w[col][row], s.top()[col][row], 1e-5f);
}

TEST(SceneNodeTest, ChangingAParentMovesTheSubtree) {
    SceneNode root("root");
    SceneNode& child = root.addChild("child", glm::translate(glm::mat4(1), {0, 1, 0}));
    root.setLocal(glm::translate(glm::mat4(1), {10, 0, 0}));
    const glm::vec4 p = child.worldTransform() * glm::vec4(0, 0, 0, 1);
    EXPECT_EQ(p, glm::vec4(10, 1, 0, 1));
}
