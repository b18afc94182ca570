// Scene objects: the matrix stack's composition against hand-multiplied matrices for a nested
// example, standing on the ground, the built-in meshes' shape, and the scene file's [[objects]].
#include <glm/ext/matrix_transform.hpp>
#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "engine/render/Meshes.h"
#include "engine/scene/Objects.h"
#include "engine/scene/Scene.h"

using namespace tessera;

namespace {

void expectNear(const glm::dmat4& a, const glm::dmat4& b, const char* what) {
    // Double products of a few terms of magnitude up to 40: a few ulps apart at most.
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) EXPECT_NEAR(a[c][r], b[c][r], 1e-12) << what << " [" << c << "][" << r << "]";
}

terrain::Heightmap flat(float height) {
    return terrain::Heightmap::fromSamples(9, 9, std::vector<float>(81, height), terrain::squareTexels(1.0, 0.0, 10.0, 16384), "flat")
        .value();
}

}  // namespace

TEST(ObjectsTest, ComposesTranslateRotateScaleDownTheTreeAsHandMultiplied) {
    scene::SceneObject root, child, grandchild, sibling;
    root.translate = {10.0, 5.0, 20.0};
    root.degrees = 90.0;
    root.scale = glm::dvec3(2.0);
    child.translate = {1.0, -0.75, 0.0};
    child.spinDegreesPerSecond = 30.0;  // 60 degrees at 2 s
    child.scale = glm::dvec3(0.75);
    grandchild.mesh = render::MeshKind::Cone;
    grandchild.translate = {-1.0, -0.75, 0.0};
    grandchild.axis = {1.0, 0.0, 0.0};
    grandchild.degrees = 45.0;
    grandchild.scale = {0.5, 1.0, 0.5};
    sibling.mesh = render::MeshKind::Box;
    sibling.translate = {-1.0, -0.75, 0.0};
    child.children = {grandchild};
    root.children = {child, sibling};
    const auto placed = scene::placeObjects({root}, 2.0, flat(0.0f));
    ASSERT_EQ(placed.size(), 4u);  // parents before children, depth first

    const glm::dmat4 id(1.0);
    const glm::dmat4 mRoot = glm::translate(id, {10.0, 5.0, 20.0}) * glm::rotate(id, glm::radians(90.0), {0.0, 1.0, 0.0}) *
                             glm::scale(id, glm::dvec3(2.0));
    const glm::dmat4 mChild = mRoot * glm::translate(id, {1.0, -0.75, 0.0}) * glm::rotate(id, glm::radians(60.0), {0.0, 1.0, 0.0}) *
                              glm::scale(id, glm::dvec3(0.75));
    const glm::dmat4 mGrandchild = mChild * glm::translate(id, {-1.0, -0.75, 0.0}) *
                                   glm::rotate(id, glm::radians(45.0), {1.0, 0.0, 0.0}) * glm::scale(id, {0.5, 1.0, 0.5});
    const glm::dmat4 mSibling = mRoot * glm::translate(id, {-1.0, -0.75, 0.0});
    expectNear(placed[0].model, mRoot, "root");
    expectNear(placed[1].model, mChild, "child");
    expectNear(placed[2].model, mGrandchild, "grandchild");
    expectNear(placed[3].model, mSibling, "sibling: the child's transforms popped");
    EXPECT_EQ(placed[2].mesh, render::MeshKind::Cone);
    EXPECT_EQ(placed[3].mesh, render::MeshKind::Box);
    // The root's +x unit point: scaled to 2, turned to -z, moved.
    const glm::dvec4 p = placed[0].model * glm::dvec4(1.0, 0.0, 0.0, 1.0);
    EXPECT_NEAR(p.x, 10.0, 1e-12);
    EXPECT_NEAR(p.z, 18.0, 1e-12);
}

TEST(ObjectsTest, StandsOnTheGroundWithItsBaseAtTheTerrainsHeight) {
    scene::SceneObject o;
    o.mesh = render::MeshKind::Box;
    o.translate = {40.0, 3.0, 40.0};  // 3 m above the ground
    o.scale = {1.0, 4.0, 1.0};
    o.onGround = true;
    const auto placed = scene::placeObjects({o}, 0.0, flat(120.0f));
    ASSERT_EQ(placed.size(), 1u);
    const glm::dvec4 base = placed[0].model * glm::dvec4(0.0, -1.0, 0.0, 1.0);  // the unit mesh's base
    EXPECT_DOUBLE_EQ(base.y, 123.0);
}

TEST(ObjectsTest, MeshesAreUnitClosedOutwardFacing) {
    for (render::MeshKind kind : {render::MeshKind::Sphere, render::MeshKind::Box, render::MeshKind::Cone}) {
        const render::Mesh m = render::makeMesh(kind);
        const std::string name(render::meshName(kind));
        ASSERT_FALSE(m.indices.empty()) << name;
        ASSERT_EQ(m.indices.size() % 3, 0u) << name;
        float lowest = 1.0f;
        for (const render::MeshVertex& v : m.vertices) {
            for (int k = 0; k < 3; ++k) EXPECT_LE(std::abs(v.position[k]), 1.0f + 1e-6f) << name;
            EXPECT_NEAR(glm::length(v.normal), 1.0f, 1e-5f) << name;
            lowest = std::min(lowest, v.position.y);
        }
        EXPECT_EQ(lowest, -1.0f) << name << ": its base is what on_ground stands on";
        for (std::size_t i = 0; i < m.indices.size(); i += 3) {
            const glm::vec3 a = m.vertices[m.indices[i]].position, b = m.vertices[m.indices[i + 1]].position,
                            c = m.vertices[m.indices[i + 2]].position;
            const glm::vec3 face = glm::cross(b - a, c - a);
            EXPECT_GT(glm::length(face), 1e-4f) << name << " triangle " << i / 3 << " has no area";
            // Counter-clockwise from outside: the face normal agrees with the vertices' normals.
            const glm::vec3 n = m.vertices[m.indices[i]].normal + m.vertices[m.indices[i + 1]].normal +
                                m.vertices[m.indices[i + 2]].normal;
            EXPECT_GT(glm::dot(face, n), 0.0f) << name << " triangle " << i / 3;
        }
        EXPECT_EQ(render::meshBytes(kind), std::int64_t(m.vertices.size() * 24 + m.indices.size() * 4)) << name;
    }
}

TEST(ObjectsTest, TheLecturesHierarchyReadsAsThirtyOneSpheresFiveDeep) {
    const auto s = scene::loadScene(TESSERA_HEIGHTMAPS "/hills_spheres.toml");
    ASSERT_TRUE(s) << s.error().message;
    ASSERT_EQ(s.value().objects.size(), 1u);
    int count = 0, deepest = 0;
    const auto walk = [&](const auto& self, const scene::SceneObject& o, int depth) -> void {
        ++count;
        deepest = std::max(deepest, depth);
        EXPECT_EQ(o.children.size(), depth < 4 ? 2u : 0u);
        if (depth > 0) {
            EXPECT_EQ(o.scale, glm::dvec3(0.75));
            EXPECT_EQ(std::abs(o.translate.x), 1.0);
            EXPECT_EQ(o.translate.y, -0.75);
            EXPECT_NE(o.spinDegreesPerSecond, 0.0);
        }
        for (const auto& c : o.children) self(self, c, depth + 1);
    };
    walk(walk, s.value().objects.front(), 0);
    EXPECT_EQ(count, 31);
    EXPECT_EQ(deepest, 4);
    EXPECT_TRUE(s.value().objects.front().onGround);
}

TEST(ObjectsTest, BadObjectTablesAreRefusedNamingTheObjectAndKey) {
    const std::string base = "tessera_scene = 1\n[terrain]\nheightmap = 'a.png'\n";
    const struct {
        const char* text;
        const char* mentions;
    } cases[] = {
        {"[[objects]]\nmesh = 'torus'\n", "[objects[0]] mesh 'torus' is not sphere, box or cone"},
        {"[[objects]]\ncolour = [1, 0, 0]\n", "[objects[0]] needs a mesh (sphere, box or cone)"},
        {"[[objects]]\nmesh = 'box'\nscale = -1\n", "[objects[0]] scale must be positive"},
        {"[[objects]]\nmesh = 'box'\nrotate = { axis = [0, 0, 0], degrees = 3 }\n", "[objects[0].rotate] axis must not be zero"},
        {"[[objects]]\nmesh = 'box'\nrotate = 30\n", "[objects[0]] rotate must be a table"},
        {"[[objects]]\nmesh = 'box'\nwobble = 1\n", "unknown key 'wobble' in [objects[0]]"},
        {"[[objects]]\nmesh = 'box'\n[[objects.children]]\nmesh = 'cone'\non_ground = true\n",
         "[objects[0].children[0]] on_ground is for top-level objects"},
        {"tessera_scene = 1\nobjects = 3\n[terrain]\nheightmap = 'a.png'\n", "'objects' must be an array of tables"},
    };
    for (const auto& c : cases) {
        const std::string text = std::string(c.text).rfind("tessera_scene", 0) == 0 ? c.text : base + c.text;
        const auto s = scene::parseScene(text, "t.toml", "/");
        ASSERT_FALSE(s) << c.text;
        EXPECT_NE(s.error().message.find(c.mentions), std::string::npos) << s.error().message;
    }
    // Nesting past the limit (a file can nest as deep as it likes; the parser stops at 16).
    std::string deep = base;
    for (int level = 0; level <= scene::kMaxObjectDepth + 1; ++level) {
        deep += "[[objects";
        for (int k = 0; k < level; ++k) deep += ".children";
        deep += "]]\nmesh = 'sphere'\n";
    }
    const auto s = scene::parseScene(deep, "t.toml", "/");
    ASSERT_FALSE(s);
    EXPECT_NE(s.error().message.find("nests deeper than 16 levels"), std::string::npos) << s.error().message;
}
