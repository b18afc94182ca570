// Scene node tree.
#include "engine/math/SceneNode.h"

namespace tessera::math {

SceneNode& SceneNode::addChild(std::string name, const glm::mat4& local) {
    auto child = std::make_unique<SceneNode>(std::move(name), local);
    child->mParent = this;
    mChildren.push_back(std::move(child));
    return *mChildren.back();
}

glm::mat4 SceneNode::worldTransform() const {
    return mParent ? mParent->worldTransform() * mLocal : mLocal;
}

}  // namespace tessera::math
