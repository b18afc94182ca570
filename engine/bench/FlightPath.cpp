// Flight path parsing, interpolation and the default flight.
#include "engine/bench/FlightPath.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <glm/geometric.hpp>

#include "engine/terrain/OverviewCamera.h"

namespace tessera::bench {
namespace {

core::Error bad(const std::string& name, int line, const std::string& why) {
    return core::makeError(core::ErrorCode::FileCorrupt,
                           "flight '" + name + "'" + (line > 0 ? ":" + std::to_string(line) : "") + ": " + why);
}

// A million kilometres and some thirty years: beyond these no flight over terrain is meant, and
// a camera built from such values would overflow in its own arithmetic.
constexpr double kMaxCoordinate = 1e9, kMaxTime = 1e9;

bool inRange(double v, double limit) { return std::isfinite(v) && std::fabs(v) <= limit; }
bool inRange(const glm::dvec3& v) {
    return inRange(v.x, kMaxCoordinate) && inRange(v.y, kMaxCoordinate) && inRange(v.z, kMaxCoordinate);
}

// Shortest text that reads back as the same double.
std::string exact(double v) {
    char buffer[32];
    const auto end = std::to_chars(buffer, buffer + sizeof buffer, v).ptr;
    return std::string(buffer, end);
}

// Cubic Hermite with Catmull-Rom tangents scaled for uneven key spacing.
glm::dvec3 hermite(const std::vector<Keyframe>& k, std::size_t i, double u, glm::dvec3 Keyframe::*field) {
    const auto tangent = [&](std::size_t j) {
        const std::size_t a = j == 0 ? 0 : j - 1, b = std::min(j + 1, k.size() - 1);
        return (k[b].*field - k[a].*field) / (k[b].time - k[a].time);
    };
    const double h = k[i + 1].time - k[i].time;
    const double u2 = u * u, u3 = u2 * u;
    return (2 * u3 - 3 * u2 + 1) * (k[i].*field) + (u3 - 2 * u2 + u) * h * tangent(i) +
           (-2 * u3 + 3 * u2) * (k[i + 1].*field) + (u3 - u2) * h * tangent(i + 1);
}

}  // namespace

core::Result<FlightPath> FlightPath::fromKeyframes(std::vector<Keyframe> keys, const std::string& name) {
    if (keys.size() < 2) return bad(name, 0, "needs at least two keyframes, has " + std::to_string(keys.size()));
    for (std::size_t i = 0; i < keys.size(); ++i) {
        if (!inRange(keys[i].time, kMaxTime) || !inRange(keys[i].eye) || !inRange(keys[i].target))
            return bad(name, 0, "keyframe " + std::to_string(i + 1) + " has a value that is not finite or beyond 1e9");
        if (i > 0 && !(keys[i].time > keys[i - 1].time))
            return bad(name, 0, "keyframe " + std::to_string(i + 1) + " is not later than the one before");
        if (keys[i].eye == keys[i].target)
            return bad(name, 0, "keyframe " + std::to_string(i + 1) + " looks at its own eye point");
    }
    FlightPath path;
    path.mKeys = std::move(keys);
    path.mName = name;
    return path;
}

core::Result<FlightPath> FlightPath::parse(std::string_view text, const std::string& name) {
    std::istringstream in{std::string(text)};
    std::string line;
    int number = 0;
    bool header = false;
    std::vector<Keyframe> keys;
    while (std::getline(in, line)) {
        ++number;
        if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
        std::istringstream fields(line);
        std::string first;
        if (!(fields >> first)) continue;
        if (!header) {
            int version = 0;
            if (first != "tessera-flight" || !(fields >> version) || version != 1)
                return bad(name, number, "the first line must be 'tessera-flight 1'");
            header = true;
            continue;
        }
        Keyframe k;
        std::istringstream values(line);
        if (!(values >> k.time >> k.eye.x >> k.eye.y >> k.eye.z >> k.target.x >> k.target.y >> k.target.z))
            return bad(name, number, "expected 7 finite numbers: time, eye x y z, target x y z");
        std::string extra;
        if (values >> extra) return bad(name, number, "unexpected '" + extra + "' after the 7 numbers");
        if (!inRange(k.time, kMaxTime) || !inRange(k.eye) || !inRange(k.target))
            return bad(name, number, "a value is not finite or beyond 1e9 (metres or seconds)");
        if (!keys.empty() && !(k.time > keys.back().time))
            return bad(name, number, "time " + std::to_string(k.time) + " is not later than the keyframe before");
        if (k.eye == k.target) return bad(name, number, "eye and target are the same point");
        keys.push_back(k);
    }
    if (!header) return bad(name, 0, "empty: the first line must be 'tessera-flight 1'");
    return fromKeyframes(std::move(keys), name);
}

core::Result<FlightPath> FlightPath::load(const std::filesystem::path& path) {
    std::ifstream in(path);
    if (!in) return core::makeError(core::ErrorCode::FileUnreadable, "flight '" + path.string() + "': cannot read");
    std::stringstream text;
    text << in.rdbuf();
    return parse(text.str(), path.string());
}

FlightPath FlightPath::overview(const terrain::Heightmap& map, double focalPx) {
    const glm::dvec3 e = terrain::worldExtent(map);
    const double size = std::max(e.x, e.z);
    double floorMetres = 0.0;
    for (int z = 0; z + 1 < map.height(); ++z)
        for (int x = 0; x + 1 < map.width(); ++x)
            floorMetres = std::max(floorMetres, std::fabs(double(map.at(x, z)) + map.at(x + 1, z + 1) - map.at(x + 1, z) -
                                                          map.at(x, z + 1)) / 4.0);
    const double clearance = std::max(size * 0.12, floorMetres * focalPx / 0.45);
    const glm::dvec3 centre(e.x * 0.5, map.minHeight(), e.z * 0.5);
    std::vector<Keyframe> keys;
    constexpr int kKeys = 9;
    for (int i = 0; i < kKeys; ++i) {
        const double a = 2.0 * 3.14159265358979 * i / (kKeys - 1) * 0.75 + 2.3;
        const double radius = size * (0.42 - 0.12 * std::sin(a * 1.7));
        const glm::dvec3 eye = centre + glm::dvec3(std::cos(a) * radius, map.maxHeight() - map.minHeight() + clearance,
                                                   std::sin(a) * radius);
        const glm::dvec3 target = centre + glm::dvec3(std::cos(a + 0.9) * radius * 0.25, 0.0, std::sin(a + 0.9) * radius * 0.25);
        keys.push_back({2.0 * i, eye, target});
    }
    return fromKeyframes(std::move(keys), "overview").value();
}

FlightPath FlightPath::low(const terrain::Heightmap& map, double clearance) {
    const glm::dvec3 e = terrain::worldExtent(map);
    const glm::dvec2 texel(map.spacing());
    constexpr int kKeys = 25;  // a keyframe every 15 degrees, the last closing the loop
    constexpr double kPi = 3.14159265358979;
    const auto onPath = [&](double a) { return glm::dvec2(e.x * (0.5 + 0.3 * std::cos(a)), e.z * (0.5 + 0.3 * std::sin(a))); };
    // The highest ground within `radius` metres of a point, so the spline between keyframes,
    // which stays within a keyframe's spacing of them, never dips under the terrain.
    const auto groundNear = [&](glm::dvec2 p, double radius) {
        const int rx = static_cast<int>(std::ceil(radius / texel.x)), rz = static_cast<int>(std::ceil(radius / texel.y));
        const int cx = static_cast<int>(std::lround(p.x / texel.x)), cz = static_cast<int>(std::lround(p.y / texel.y));
        float top = map.minHeight();
        for (int z = std::max(0, cz - rz); z <= std::min(map.height() - 1, cz + rz); ++z)
            for (int x = std::max(0, cx - rx); x <= std::min(map.width() - 1, cx + rx); ++x) top = std::max(top, map.at(x, z));
        return double(top);
    };
    const double spacing = glm::length(onPath(0.0) - onPath(2.0 * kPi / (kKeys - 1)));
    const double ahead = 0.25 * std::max(e.x, e.z), down = std::tan(5.0 * kPi / 180.0);
    std::vector<Keyframe> keys;
    for (int i = 0; i < kKeys; ++i) {
        const double a = 2.0 * kPi * i / (kKeys - 1);
        const glm::dvec2 p = onPath(a);
        const glm::dvec2 tangent = glm::normalize(onPath(a + 1e-3) - onPath(a - 1e-3));
        const glm::dvec3 eye(p.x, groundNear(p, 1.5 * spacing) + clearance, p.y);
        const glm::dvec3 target = eye + glm::dvec3(tangent.x * ahead, -down * ahead, tangent.y * ahead);
        keys.push_back({2.5 * i, eye, target});
    }
    return fromKeyframes(std::move(keys), "low").value();
}

Keyframe FlightPath::at(double t) const {
    t = std::clamp(t, mKeys.front().time, mKeys.back().time);
    std::size_t i = 0;
    while (i + 2 < mKeys.size() && t > mKeys[i + 1].time) ++i;
    const double u = (t - mKeys[i].time) / (mKeys[i + 1].time - mKeys[i].time);
    return {t, hermite(mKeys, i, u, &Keyframe::eye), hermite(mKeys, i, u, &Keyframe::target)};
}

std::string FlightPath::serialize() const {
    std::string out = "tessera-flight 1\n# seconds  eye x y z  target x y z\n";
    for (const Keyframe& k : mKeys)
        out += exact(k.time) + "  " + exact(k.eye.x) + " " + exact(k.eye.y) + " " + exact(k.eye.z) + "  " +
               exact(k.target.x) + " " + exact(k.target.y) + " " + exact(k.target.z) + "\n";
    return out;
}

}  // namespace tessera::bench
