// A scene node tree: a node's world transform is the ordered product of its ancestors' local ones.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>

namespace tessera::math {

class SceneNode {
public:
    explicit SceneNode(std::string name, const glm::mat4& local = glm::mat4(1.0f))
        : mName(std::move(name)), mLocal(local) {}
    SceneNode(const SceneNode&) = delete;
    SceneNode& operator=(const SceneNode&) = delete;

    /// Adds a child and returns it; the node owns its children.
    SceneNode& addChild(std::string name, const glm::mat4& local = glm::mat4(1.0f));

    void setLocal(const glm::mat4& local) { mLocal = local; }
    const glm::mat4& local() const { return mLocal; }
    /// root.local * ... * parent.local * local.
    glm::mat4 worldTransform() const;

    const std::string& name() const { return mName; }
    const SceneNode* parent() const { return mParent; }
    const std::vector<std::unique_ptr<SceneNode>>& children() const { return mChildren; }

private:
    std::string mName;
    glm::mat4 mLocal;
    SceneNode* mParent = nullptr;
    std::vector<std::unique_ptr<SceneNode>> mChildren;
};

}  // namespace tessera::math
