// A recorded or scripted camera flight: keyframes in a small text format, played back with
// smooth (C1, Catmull-Rom) interpolation of eye and target.
//
//   tessera-flight 1
//   # seconds  eye x y z  target x y z   (world metres; '#' starts a comment)
//   0    -500 2400 9000   3800 300 3800
//   4.5  ...
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

#include "engine/core/Result.h"
#include "engine/terrain/Heightmap.h"

namespace tessera::bench {

struct Keyframe {
    double time = 0.0;
    glm::dvec3 eye{0.0};
    glm::dvec3 target{0.0};
};

class FlightPath {
public:
    /// At least two keyframes, strictly increasing times, finite values, eye != target.
    /// FileCorrupt names the file and line of the first problem.
    static core::Result<FlightPath> parse(std::string_view text, const std::string& name);
    static core::Result<FlightPath> load(const std::filesystem::path& path);
    static core::Result<FlightPath> fromKeyframes(std::vector<Keyframe> keys, const std::string& name);
    /// A default flight derived from the terrain: a slow loop around the centre, high enough above
    /// the highest ground that the full-resolution surface's own error (its departure from the
    /// bilinear surface, at most |h00 + h11 - h10 - h01| / 4 in a texel cell) stays under 0.45 px
    /// for a camera of this focal length in pixels (0: no such bound, only a clearance of 12% of
    /// the map's size, a lower and more scenic flight).
    static FlightPath overview(const terrain::Heightmap& map, double focalPx);
    /// The way `fly` is used: a loop at 30% of the map's size around its centre, `clearance` metres
    /// above the highest ground within a keyframe's spacing of the path, looking ahead along it to
    /// the horizon (5 degrees down).
    static FlightPath low(const terrain::Heightmap& map, double clearance = 300.0);

    /// The pose at time t seconds (clamped to the flight).
    Keyframe at(double t) const;
    double duration() const { return mKeys.back().time - mKeys.front().time; }
    double start() const { return mKeys.front().time; }
    /// "overview", "low", or the file it was read from.
    const std::string& name() const { return mName; }
    const std::vector<Keyframe>& keyframes() const { return mKeys; }
    std::string serialize() const;

private:
    std::vector<Keyframe> mKeys;
    std::string mName;
};

}  // namespace tessera::bench
