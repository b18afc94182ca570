// A free-flying camera over a heightmap: mouse look, WASD/QE flight, speed on the scroll wheel and
// Shift, time-based motion, never below the ground plus a clearance, never looking straight up or
// down (so the look-at up vector is never parallel to the view).
#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "engine/terrain/Heightmap.h"

namespace tessera::fly {

struct FlyInput {
    bool forward = false, back = false, left = false, right = false, up = false, down = false;
    bool fast = false;      // Shift: four times the speed
    glm::dvec2 look{0.0};   // mouse motion in pixels while looking
    double scroll = 0.0;    // wheel steps: each multiplies the speed by 1.25
};

class FlyCamera {
public:
    FlyCamera(const glm::dvec3& eye, const glm::dvec3& target, double speed);

    /// Advances by dt seconds (time-based: the same distance whatever the frame rate).
    void update(double dt, const FlyInput& input, const terrain::Heightmap& map);
    /// Places the camera on a pose (flight playback), kept above the ground too.
    void setPose(const glm::dvec3& eye, const glm::dvec3& target, const terrain::Heightmap& map);

    const glm::dvec3& eye() const { return mEye; }
    glm::dvec3 forward() const;
    glm::dvec3 target() const { return mEye + forward() * 100.0; }
    double speed() const { return mSpeed; }
    /// Metres above the ground directly below (bilinear height).
    double altitude(const terrain::Heightmap& map) const;
    /// Keep-out distance above the ground, metres.
    double clearance() const { return mClearance; }

private:
    void keepAboveGround(const terrain::Heightmap& map);

    glm::dvec3 mEye;
    double mYaw = 0.0, mPitch = 0.0;  // radians; yaw 0 looks along +x
    double mSpeed;
    double mClearance;
};

}  // namespace tessera::fly
