// A scene file (TOML): the terrain, the camera and what the frame asks for, so a frame can be
// described once and rendered again. Every key is checked; an unknown key or a bad value is an
// error naming the file, the key and the value.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include <glm/vec3.hpp>

#include "engine/core/Result.h"
#include "engine/math/Camera.h"
#include "engine/render/EffectParams.h"
#include "engine/render/RenderKey.h"
#include "engine/scene/Objects.h"
#include "engine/terrain/ErrorReference.h"
#include "engine/terrain/Heightmap.h"
#include "engine/terrain/PatchTree.h"

namespace tessera::scene {

struct Scene {
    std::string source;  // the file it came from, for errors found later (heightmap, camera)
    std::filesystem::path heightmap;  // resolved against the scene file's folder
    terrain::HeightmapOptions heightmapOptions;
    /// [terrain] imagery: an image draped over the map (raster/Imagery.h), resolved as the
    /// heightmap is; empty: none, and the frame's colour is the height ramp or the materials.
    std::filesystem::path imagery;
    /// The defaults of every command (a command line is made a scene): the tree that makes
    /// error-bounded LOD cheap, error-bounded at 1 px against the data under equal spacing.
    /// 0: fitted to the map (render::fittedPatchTexels): terrain::kDefaultPatchTexels, or larger
    /// where its error tables would pass their budget or the driver's table limit.
    int patchTexels = 0;
    int patchLevels = 0;  // PatchTree levels; 0: as many as fit
    // Where the terrain's model origin lies in the world; unset: where a projected map's
    // georeferencing puts it (x east, z south, so z = -northing), else the origin.
    std::optional<glm::dvec3> worldOffset;
    /// Eye and target in the terrain's model space (the world offset is added); unset: the overview.
    std::optional<glm::dvec3> eye, target;
    /// Fov, near, far, up and depth mode; aspect comes from the size. The command line's defaults
    /// are these (RenderCommand reads them from here).
    math::CameraDesc camera{.fovYDegrees = 50.0};
    bool nearFarSet = false;  // near/far given in the file, else from the eye's clearance (frameCamera())
    bool depthSet = false;    // the depth mode given in the file, else reversed-Z without near/far
    int width = 640, height = 480, msaa = 4;
    /// Drawn at this many times the size in each direction and box-filtered down; LOD is chosen for
    /// the output size, so the triangles do not change with it.
    int supersample = 1;
    /// Shading, spacing, policy, effects (culling, lod-colour). Culling is on unless the file's
    /// `effects` list leaves it out: the same default as the command line, so a frame is the same
    /// whichever way it was described.
    render::RenderKey key{render::Shading::Phong, terrain::Spacing::Equal, terrain::LodPolicy::ErrorBounded,
                          render::kEffectCulling};
    /// Unset in the file: the policy's default (terrain::knobRange()).
    float knob = terrain::knobRange(terrain::LodPolicy::ErrorBounded).byDefault;
    /// At most this many triangles a frame, the knob coarsened to fit (`[render] triangle_budget`;
    /// render::TerrainSettings::triangleBudget); 0: none.
    std::int64_t triangleBudget = 0;
    /// fly and the benchmark's timed frames: a triangle budget each frame from the last frames'
    /// times, to hold this many milliseconds (`[render] frame_budget_ms`; render::FrameTimeBudget); 0: none.
    double frameBudgetMs = 0.0;
    /// What error-bounded LOD's knob counts against (`[render] error_reference`).
    terrain::ErrorReference errorReference = terrain::ErrorReference::Data;
    bool wireframe = false;
    /// [contours], [fog], [edges] and [particles]: given only with the effect they belong to.
    render::EffectParams params;
    /// [[objects]]: the scene graph's roots, in the terrain's model space.
    std::vector<SceneObject> objects;
    /// Seconds into the scene, for the objects' spin (render; fly counts its own time from here).
    double time = 0.0;
};

/// Objects nest at most this deep and number at most this many (the lecture's hierarchy of
/// depth 5 has 31).
inline constexpr int kMaxObjectDepth = 16;
inline constexpr int kMaxObjects = 10000;

/// Parses TOML text; `source` names it in errors, relative heightmap paths resolve against `baseDir`.
core::Result<Scene> parseScene(std::string_view text, const std::string& source, const std::filesystem::path& baseDir);
/// Reads and parses a file (FileUnreadable when it cannot be read).
core::Result<Scene> loadScene(const std::filesystem::path& path);

}  // namespace tessera::scene
