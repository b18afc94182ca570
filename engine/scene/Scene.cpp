// Scene files through toml++: every table and key checked, errors name the file, key and value.
#include "engine/scene/Scene.h"

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <type_traits>

#include <toml++/toml.h>

#include "engine/raster/SourceAccess.h"
#include "engine/render/FrameTimeBudget.h"
#include "engine/terrain/PatchTree.h"

namespace tessera::scene {
namespace {

// A number node's value, integers included (value<double>() is empty for them).
double numberOf(const toml::node& n) { return n.is_integer() ? double(*n.value<std::int64_t>()) : *n.value<double>(); }

class Reader {
public:
    Reader(std::string source) : mSource(std::move(source)) {}

    core::Error error(const std::string& what) const { return error(core::ErrorCode::InvalidValue, what); }
    core::Error error(core::ErrorCode code, const std::string& what) const {
        return core::makeError(code, "scene '" + mSource + "': " + what);
    }

    /// Refuses keys outside `known`, so a misspelt key is not silently ignored.
    core::Status keys(const toml::table& table, const std::string& where, const std::set<std::string>& known) const {
        for (const auto& [key, node] : table)
            if (!known.count(std::string(key.str()))) {
                std::string list;
                for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
                return error("unknown key '" + std::string(key.str()) + "' in " + where + " (it takes " + list + ")");
            }
        return core::Ok{};
    }

    core::Result<const toml::table*> table(const toml::table& root, const char* name, bool required) const {
        const toml::node* node = root.get(name);
        if (!node) {
            if (required) return error("missing table [" + std::string(name) + "]");
            return static_cast<const toml::table*>(nullptr);
        }
        if (!node->is_table()) return error("'" + std::string(name) + "' must be a table");
        return node->as_table();
    }

    template <class T>
    core::Status number(const toml::table& t, const std::string& where, const char* key, T& out) const {
        const toml::node* node = t.get(key);
        if (!node) return core::Ok{};
        if (!node->is_number()) return error("[" + where + "] " + key + " must be a number");
        const double v = numberOf(*node);
        if (!std::isfinite(v)) return error("[" + where + "] " + key + " is not finite");
        if constexpr (std::is_integral_v<T>) {
            if (v != std::floor(v) || std::fabs(v) > 1e9) return error("[" + where + "] " + key + " must be an integer");
        }
        out = static_cast<T>(v);
        return core::Ok{};
    }

    core::Result<std::optional<std::string>> text(const toml::table& t, const std::string& where, const char* key) const {
        const toml::node* node = t.get(key);
        if (!node) return std::optional<std::string>();
        if (!node->is_string()) return error("[" + where + "] " + key + " must be a string");
        return std::optional<std::string>(*node->value<std::string>());
    }

    /// A name from a fixed set: `parse` gives std::optional<T>, `choices` lists them for the error.
    template <class T, class Parse>
    core::Status named(const toml::table& t, const std::string& where, const char* key, Parse parse,
                       const char* choices, T& out) const {
        auto name = text(t, where, key);
        if (!name) return name.error();
        if (!name.value()) return core::Ok{};
        const std::optional<T> v = parse(*name.value());
        if (!v) return error("[" + where + "] " + key + " '" + *name.value() + "' is not " + choices);
        out = *v;
        return core::Ok{};
    }

    core::Status boolean(const toml::table& t, const std::string& where, const char* key, bool& out) const {
        const toml::node* node = t.get(key);
        if (!node) return core::Ok{};
        if (!node->is_boolean()) return error("[" + where + "] " + key + " must be true or false");
        out = *node->value<bool>();
        return core::Ok{};
    }

    /// A spacing: one number for both directions, or [east, south]; positive and finite.
    core::Status spacing(const toml::table& t, const std::string& where, const char* key,
                         std::optional<glm::dvec2>& out) const {
        const toml::node* node = t.get(key);
        if (!node) return core::Ok{};
        const std::string what = "[" + where + "] " + key;
        const toml::array* a = node->as_array();
        if (!node->is_number() && !(a && a->size() == 2 && a->get(0)->is_number() && a->get(1)->is_number()))
            return error(what + " must be a number or an array of 2 numbers [east, south]");
        const glm::dvec2 v = a ? glm::dvec2(numberOf(*a->get(0)), numberOf(*a->get(1))) : glm::dvec2(numberOf(*node));
        for (double s : {v.x, v.y})
            if (!(s > 0.0) || !std::isfinite(s)) return error(what + " " + std::to_string(s) + " must be positive");
        out = v;
        return core::Ok{};
    }

    /// Like number(): `out` (a dvec3 or an optional one) is left as it is when the key is absent.
    template <class Out>
    core::Status vec3(const toml::table& t, const std::string& where, const char* key, Out& out) const {
        const toml::node* node = t.get(key);
        if (!node) return core::Ok{};
        const toml::array* a = node->as_array();
        if (!a || a->size() != 3) return error("[" + where + "] " + key + " must be an array of 3 numbers");
        glm::dvec3 v(0.0);
        for (int i = 0; i < 3; ++i) {
            const toml::node& e = *a->get(static_cast<std::size_t>(i));
            if (!e.is_number()) return error("[" + where + "] " + key + " must be an array of 3 numbers");
            v[i] = numberOf(e);
            if (!std::isfinite(v[i])) return error("[" + where + "] " + key + " is not finite");
        }
        out = v;
        return core::Ok{};
    }

private:
    std::string mSource;
};

#define TESSERA_TRY(expr)              \
    if (auto s_ = (expr); !s_) return s_.error()

core::Status readTerrain(const Reader& r, const toml::table& t, const std::filesystem::path& baseDir, Scene& s) {
    TESSERA_TRY(r.keys(t, "[terrain]", {"heightmap", "height_scale", "height_offset", "texel_size", "encoding", "fill_voids",
                                         "patch_texels", "patch_levels", "world_offset", "imagery"}));
    auto path = r.text(t, "terrain", "heightmap");
    if (!path) return path.error();
    if (!path.value() || path.value()->empty()) return r.error("[terrain] heightmap is missing");
    s.heightmap = std::filesystem::path(*path.value());
    if (s.heightmap.is_relative() && !raster::isConnectionName(*path.value())) s.heightmap = baseDir / s.heightmap;
    auto imagery = r.text(t, "terrain", "imagery");
    if (!imagery) return imagery.error();
    if (imagery.value()) {
        if (imagery.value()->empty()) return r.error("[terrain] imagery is empty: name an image or leave the key out");
        s.imagery = std::filesystem::path(*imagery.value());
        if (s.imagery.is_relative() && !raster::isConnectionName(*imagery.value())) s.imagery = baseDir / s.imagery;
    }
    TESSERA_TRY(r.number(t, "terrain", "height_scale", s.heightmapOptions.heightScale));
    TESSERA_TRY(r.number(t, "terrain", "height_offset", s.heightmapOptions.heightOffset));
    TESSERA_TRY(r.spacing(t, "terrain", "texel_size", s.heightmapOptions.texelSize));
    TESSERA_TRY(r.named(t, "terrain", "encoding", raster::parseEncoding, raster::encodingNames().c_str(),
                        s.heightmapOptions.encoding));
    TESSERA_TRY(r.boolean(t, "terrain", "fill_voids", s.heightmapOptions.fillVoids));
    TESSERA_TRY(r.number(t, "terrain", "patch_texels", s.patchTexels));
    if (s.patchTexels < 0 || s.patchTexels > 4096)
        return r.error("[terrain] patch_texels " + std::to_string(s.patchTexels) + " is outside 0..4096 (0: fitted to the map)");
    TESSERA_TRY(r.number(t, "terrain", "patch_levels", s.patchLevels));
    if (s.patchLevels < 0 || s.patchLevels > terrain::kMaxPatchLevels)
        return r.error("[terrain] patch_levels " + std::to_string(s.patchLevels) + " is outside 0.." +
                       std::to_string(terrain::kMaxPatchLevels));
    return r.vec3(t, "terrain", "world_offset", s.worldOffset);
}

core::Status readCamera(const Reader& r, const toml::table& t, Scene& s) {
    TESSERA_TRY(r.keys(t, "[camera]", {"eye", "target", "up", "fov", "near", "far", "depth"}));
    TESSERA_TRY(r.vec3(t, "camera", "eye", s.eye));
    TESSERA_TRY(r.vec3(t, "camera", "target", s.target));
    TESSERA_TRY(r.vec3(t, "camera", "up", s.camera.up));
    TESSERA_TRY(r.number(t, "camera", "fov", s.camera.fovYDegrees));
    if (!(s.camera.fovYDegrees > 0.0 && s.camera.fovYDegrees < 180.0))
        return r.error("[camera] fov " + std::to_string(s.camera.fovYDegrees) + " is outside (0, 180) degrees");
    s.nearFarSet = t.contains("near") || t.contains("far");
    if (s.nearFarSet && !(t.contains("near") && t.contains("far"))) return r.error("[camera] near and far go together");
    TESSERA_TRY(r.number(t, "camera", "near", s.camera.near));
    TESSERA_TRY(r.number(t, "camera", "far", s.camera.far));
    if (s.nearFarSet && !(s.camera.near > 0.0 && s.camera.far > s.camera.near))
        return r.error("[camera] near " + std::to_string(s.camera.near) + " and far " + std::to_string(s.camera.far) +
                       " must satisfy 0 < near < far");
    const auto parseDepth = [](const std::string& name) -> std::optional<math::DepthMode> {
        if (name == "classic") return math::DepthMode::Classic;
        if (name == "reversed-z") return math::DepthMode::ReversedZ;
        return std::nullopt;
    };
    s.depthSet = t.contains("depth");
    return r.named(t, "camera", "depth", parseDepth, "classic or reversed-z", s.camera.depth);
}

core::Status readRender(const Reader& r, const toml::table& t, Scene& s) {
    TESSERA_TRY(r.keys(t, "[render]", {"width", "height", "msaa", "supersample", "shading", "spacing", "policy", "knob", "effects",
                                        "wireframe", "time", "error_reference", "triangle_budget", "frame_budget_ms"}));
    TESSERA_TRY(r.number(t, "render", "time", s.time));
    if (!(s.time >= 0.0 && s.time <= 1e6)) return r.error("[render] time " + std::to_string(s.time) + " is outside 0..1000000 seconds");
    TESSERA_TRY(r.number(t, "render", "width", s.width));
    TESSERA_TRY(r.number(t, "render", "height", s.height));
    TESSERA_TRY(r.number(t, "render", "msaa", s.msaa));
    if (s.width < 1 || s.height < 1 || s.width > 16384 || s.height > 16384)
        return r.error("[render] size " + std::to_string(s.width) + "x" + std::to_string(s.height) + " is outside 1..16384");
    if (s.msaa < 0 || s.msaa > 64) return r.error("[render] msaa " + std::to_string(s.msaa) + " is outside 0..64");
    TESSERA_TRY(r.number(t, "render", "supersample", s.supersample));
    if (s.supersample < 1 || s.supersample > 8)
        return r.error("[render] supersample " + std::to_string(s.supersample) + " is outside 1..8");
    if (std::int64_t(s.width) * s.supersample > 16384 || std::int64_t(s.height) * s.supersample > 16384)
        return r.error("[render] supersample " + std::to_string(s.supersample) + " makes the drawn size exceed 16384");
    TESSERA_TRY(r.named(t, "render", "shading", render::parseShading, render::shadingNames().c_str(), s.key.shading));
    TESSERA_TRY(r.named(t, "render", "spacing", terrain::parseSpacing, terrain::spacingNames().c_str(), s.key.spacing));
    TESSERA_TRY(r.named(t, "render", "policy", terrain::parseLodPolicy, terrain::lodPolicyNames().c_str(), s.key.policy));
    s.knob = terrain::knobRange(s.key.policy).byDefault;
    TESSERA_TRY(r.number(t, "render", "knob", s.knob));
    if (const std::string problem = terrain::knobProblem(s.key.policy, s.knob); !problem.empty()) return r.error("[render] " + problem);
    TESSERA_TRY(r.number(t, "render", "triangle_budget", s.triangleBudget));
    if (s.triangleBudget < 0) return r.error("[render] triangle_budget " + std::to_string(s.triangleBudget) + " must be at least 0 (0: none)");
    TESSERA_TRY(r.number(t, "render", "frame_budget_ms", s.frameBudgetMs));
    if (!(s.frameBudgetMs >= 0.0 && s.frameBudgetMs <= render::FrameTimeBudget::kMostTargetMs))
        return r.error("[render] frame_budget_ms " + std::to_string(s.frameBudgetMs) + " is outside 0..100000 (0: none)");
    TESSERA_TRY(r.named(t, "render", "error_reference", terrain::parseErrorReference, terrain::errorReferenceNames().c_str(),
                        s.errorReference));
    TESSERA_TRY(r.boolean(t, "render", "wireframe", s.wireframe));
    if (const toml::node* e = t.get("effects")) {
        const toml::array* a = e->as_array();
        if (!a) return r.error("[render] effects must be an array of names");
        s.key.effects = 0;  // the list replaces the default
        for (const toml::node& n : *a) {
            const auto name = n.value<std::string>();
            if (!name) return r.error("[render] effects must be an array of names");
            const auto effect = render::parsePublicEffect(*name);
            if (!effect) return r.error("[render] effect '" + *name + "' is not " + render::publicEffectNames());
            // The wireframe is its own pass over the frame, not a variant of the terrain's program.
            if (*effect == render::kEffectWireframe) s.wireframe = true;
            else s.key.effects |= *effect;
        }
    }
    return core::Ok{};
}

// A surface effect's own table, read by `read` into the scene's parameters: its keys checked, and
// given only when `effects` names the effect (a fog table without the fog would be silently
// ignored otherwise).
template <class Read>
core::Status readEffectTable(const Reader& r, const toml::table& root, const char* name, render::Effect effect, Scene& s,
                             const std::set<std::string>& keys, Read read) {
    auto t = r.table(root, name, false);
    if (!t) return t.error();
    if (!t.value()) return core::Ok{};
    if (!(s.key.effects & effect))
        return r.error("[" + std::string(name) + "] is given but [render] effects does not name '" + name + "'");
    TESSERA_TRY(r.keys(*t.value(), "[" + std::string(name) + "]", keys));
    return read(r, *t.value(), s.params);
}

core::Status readContours(const Reader& r, const toml::table& t, render::EffectParams& p) {
    TESSERA_TRY(r.number(t, "contours", "interval", p.contourInterval));
    if (!(p.contourInterval > 0.0f)) return r.error("[contours] interval " + std::to_string(p.contourInterval) + " must be positive (metres)");
    TESSERA_TRY(r.number(t, "contours", "width", p.contourWidthPx));
    if (!(p.contourWidthPx > 0.0f && p.contourWidthPx <= 64.0f))
        return r.error("[contours] width " + std::to_string(p.contourWidthPx) + " is outside (0, 64] pixels");
    return core::Ok{};
}

core::Status readFog(const Reader& r, const toml::table& t, render::EffectParams& p) {
    TESSERA_TRY(r.number(t, "fog", "density", p.fogDensity));
    if (!(p.fogDensity >= 0.0f)) return r.error("[fog] density " + std::to_string(p.fogDensity) + " must be at least 0 (per metre)");
    TESSERA_TRY(r.number(t, "fog", "height_falloff", p.fogFalloff));
    if (!(p.fogFalloff >= 0.0f))
        return r.error("[fog] height_falloff " + std::to_string(p.fogFalloff) + " must be at least 0 (per metre)");
    glm::dvec3 colour(p.fogColour);
    TESSERA_TRY(r.vec3(t, "fog", "colour", colour));
    for (int i = 0; i < 3; ++i)
        if (!(colour[i] >= 0.0 && colour[i] <= 1.0)) return r.error("[fog] colour components must lie in [0, 1]");
    p.fogColour = glm::vec3(colour);
    return core::Ok{};
}

core::Status readEdges(const Reader& r, const toml::table& t, render::EffectParams& p) {
    TESSERA_TRY(r.number(t, "edges", "crease_angle", p.edgeCreaseDegrees));
    if (!(p.edgeCreaseDegrees > 0.0f && p.edgeCreaseDegrees < 180.0f))
        return r.error("[edges] crease_angle " + std::to_string(p.edgeCreaseDegrees) + " is outside (0, 180) degrees");
    TESSERA_TRY(r.number(t, "edges", "width", p.edgeWidthPx));
    if (p.edgeWidthPx < 1 || p.edgeWidthPx > 8) return r.error("[edges] width " + std::to_string(p.edgeWidthPx) + " is outside 1..8 pixels");
    return core::Ok{};
}

core::Status readParticles(const Reader& r, const toml::table& t, render::EffectParams& e) {
    render::ParticleParams& p = e.particles;
    const std::string kinds = render::particleKindNames();
    TESSERA_TRY(r.named(t, "particles", "kind", render::parseParticleKind, kinds.c_str(), p.kind));
    TESSERA_TRY(r.number(t, "particles", "count", p.count));
    if (p.count < 1 || p.count > render::kMaxParticles)
        return r.error("[particles] count " + std::to_string(p.count) + " is outside 1.." + std::to_string(render::kMaxParticles));
    double seed = p.seed;
    TESSERA_TRY(r.number(t, "particles", "seed", seed));
    if (seed != std::floor(seed) || seed < 0.0 || seed > 4294967295.0)
        return r.error("[particles] seed " + std::to_string(seed) + " is not an integer in 0..4294967295");
    p.seed = static_cast<std::uint32_t>(seed);
    glm::dvec3 wind(p.wind);
    TESSERA_TRY(r.vec3(t, "particles", "wind", wind));
    for (int i = 0; i < 3; ++i)
        if (!(std::fabs(wind[i]) <= 100.0)) return r.error("[particles] wind components must lie in [-100, 100] metres per second");
    p.wind = glm::vec3(wind);
    TESSERA_TRY(r.number(t, "particles", "steps", p.steps));
    if (p.steps < 0 || p.steps > 100000) return r.error("[particles] steps " + std::to_string(p.steps) + " is outside 0..100000");
    TESSERA_TRY(r.number(t, "particles", "volume", p.volume));
    if (!(p.volume >= 10.0f && p.volume <= 2000.0f))
        return r.error("[particles] volume " + std::to_string(p.volume) + " is outside 10..2000 metres");
    return core::Ok{};
}

core::Status readObjects(const Reader& r, const toml::table& t, const char* key, const std::string& where, int depth,
                         int& count, std::vector<SceneObject>& out);

// An [[objects]] table (`where`: e.g. "objects[0].children[1]") and its children, depth-first.
core::Status readObject(const Reader& r, const toml::table& t, const std::string& where, int depth, int& count,
                        SceneObject& o) {
    if (depth > kMaxObjectDepth) return r.error("[" + where + "] nests deeper than " + std::to_string(kMaxObjectDepth) + " levels");
    if (++count > kMaxObjects) return r.error("more than " + std::to_string(kMaxObjects) + " objects");
    TESSERA_TRY(r.keys(t, "[" + where + "]", {"mesh", "translate", "rotate", "scale", "colour", "on_ground", "children"}));
    if (!t.contains("mesh")) return r.error("[" + where + "] needs a mesh (" + render::meshNames() + ")");
    const std::string meshes = render::meshNames();
    TESSERA_TRY(r.named(t, where, "mesh", render::parseMesh, meshes.c_str(), o.mesh));
    TESSERA_TRY(r.vec3(t, where, "translate", o.translate));
    if (const toml::node* rotate = t.get("rotate")) {
        const toml::table* rt = rotate->as_table();
        if (!rt) return r.error("[" + where + "] rotate must be a table {axis = [x, y, z], degrees = D, spin = S}");
        const std::string rw = where + ".rotate";
        TESSERA_TRY(r.keys(*rt, "[" + rw + "]", {"axis", "degrees", "spin"}));
        TESSERA_TRY(r.vec3(*rt, rw, "axis", o.axis));
        if (!(glm::length(o.axis) > 0.0)) return r.error("[" + rw + "] axis must not be zero");
        TESSERA_TRY(r.number(*rt, rw, "degrees", o.degrees));
        TESSERA_TRY(r.number(*rt, rw, "spin", o.spinDegreesPerSecond));
        if (!(std::fabs(o.spinDegreesPerSecond) <= 36000.0))
            return r.error("[" + rw + "] spin " + std::to_string(o.spinDegreesPerSecond) + " is outside -36000..36000 degrees per second");
    }
    if (const toml::node* scale = t.get("scale")) {
        if (scale->is_number()) o.scale = glm::dvec3(numberOf(*scale));
        else TESSERA_TRY(r.vec3(t, where, "scale", o.scale));
        for (int i = 0; i < 3; ++i)
            if (!(o.scale[i] > 0.0) || !std::isfinite(o.scale[i]))
                return r.error("[" + where + "] scale must be positive (a number or [x, y, z])");
    }
    glm::dvec3 colour(o.colour);
    TESSERA_TRY(r.vec3(t, where, "colour", colour));
    for (int i = 0; i < 3; ++i)
        if (!(colour[i] >= 0.0 && colour[i] <= 1.0)) return r.error("[" + where + "] colour components must lie in [0, 1]");
    o.colour = glm::vec3(colour);
    TESSERA_TRY(r.boolean(t, where, "on_ground", o.onGround));
    if (o.onGround && depth > 0) return r.error("[" + where + "] on_ground is for top-level objects (a child follows its parent)");
    return readObjects(r, t, "children", where + ".children", depth + 1, count, o.children);
}

// The array of tables `key` of `t` (the file's [[objects]] or an object's children).
core::Status readObjects(const Reader& r, const toml::table& t, const char* key, const std::string& where, int depth,
                         int& count, std::vector<SceneObject>& out) {
    const toml::node* node = t.get(key);
    if (!node) return core::Ok{};
    const toml::array* a = node->as_array();
    if (!a) return r.error("'" + where + "' must be an array of tables ([[" + where + "]])");
    for (std::size_t i = 0; i < a->size(); ++i) {
        const toml::table* ot = a->get(i)->as_table();
        const std::string name = where + "[" + std::to_string(i) + "]";
        if (!ot) return r.error("'" + name + "' must be a table");
        out.emplace_back();
        TESSERA_TRY(readObject(r, *ot, name, depth, count, out.back()));
    }
    return core::Ok{};
}

}  // namespace

core::Result<Scene> parseScene(std::string_view text, const std::string& source, const std::filesystem::path& baseDir) {
    const Reader r(source);
    toml::table root;
    try {
        root = toml::parse(text, source);
    } catch (const toml::parse_error& e) {
        const auto& at = e.source().begin;
        return r.error(core::ErrorCode::FileCorrupt, "line " + std::to_string(at.line) + ", column " + std::to_string(at.column) + ": " +
                       std::string(e.description()));
    }
    TESSERA_TRY(r.keys(root, "the file", {"tessera_scene", "terrain", "camera", "render", "contours", "fog", "edges", "particles", "objects"}));
    const toml::node* version = root.get("tessera_scene");
    // is_integer() first: toml++ 3.3 converts a float to int64 without a range check (UB at 1e300).
    if (!version || !version->is_integer() || version->value<std::int64_t>() != std::optional<std::int64_t>(1))
        return r.error("the first key must be 'tessera_scene = 1' (the format version)");
    Scene s;
    s.source = source;
    auto terrain = r.table(root, "terrain", true);
    if (!terrain) return terrain.error();
    TESSERA_TRY(readTerrain(r, *terrain.value(), baseDir, s));
    auto camera = r.table(root, "camera", false);
    if (!camera) return camera.error();
    if (camera.value()) TESSERA_TRY(readCamera(r, *camera.value(), s));
    auto render = r.table(root, "render", false);
    if (!render) return render.error();
    if (render.value()) TESSERA_TRY(readRender(r, *render.value(), s));
    TESSERA_TRY(readEffectTable(r, root, "contours", render::kEffectContours, s, {"interval", "width"}, readContours));
    TESSERA_TRY(readEffectTable(r, root, "fog", render::kEffectFog, s, {"density", "height_falloff", "colour"}, readFog));
    TESSERA_TRY(readEffectTable(r, root, "edges", render::kEffectEdges, s, {"crease_angle", "width"}, readEdges));
    TESSERA_TRY(readEffectTable(r, root, "particles", render::kEffectParticles, s,
                                {"kind", "count", "seed", "wind", "steps", "volume"}, readParticles));
    int objects = 0;
    TESSERA_TRY(readObjects(r, root, "objects", "objects", 0, objects, s.objects));
    return s;
}

core::Result<Scene> loadScene(const std::filesystem::path& path) {
    std::ifstream file(path, std::ios::binary);
    std::ostringstream text;
    if (file) text << file.rdbuf();
    if (!file || std::filesystem::is_directory(path))
        return core::makeError(core::ErrorCode::FileUnreadable, "scene '" + path.string() + "': cannot be read");
    return parseScene(text.str(), path.string(), path.parent_path());
}

}  // namespace tessera::scene
