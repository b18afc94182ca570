// Fly camera motion.
#include "engine/fly/FlyCamera.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace tessera::fly {
namespace {

constexpr double kMaxPitch = 1.5;        // ~86 degrees: up is never parallel to the view
constexpr double kLookRadians = 0.0025;  // per pixel of mouse motion

}  // namespace

FlyCamera::FlyCamera(const glm::dvec3& eye, const glm::dvec3& target, double speed)
    : mEye(eye), mSpeed(speed), mClearance(std::max(1.0, speed * 0.02)) {
    const glm::dvec3 d = glm::normalize(target - eye);
    mYaw = std::atan2(d.z, d.x);
    mPitch = std::clamp(std::asin(std::clamp(d.y, -1.0, 1.0)), -kMaxPitch, kMaxPitch);
}

glm::dvec3 FlyCamera::forward() const {
    return {std::cos(mPitch) * std::cos(mYaw), std::sin(mPitch), std::cos(mPitch) * std::sin(mYaw)};
}

double FlyCamera::altitude(const terrain::Heightmap& map) const {
    return mEye.y - map.heightAt(mEye.x, mEye.z);
}

void FlyCamera::keepAboveGround(const terrain::Heightmap& map) {
    const double ground = mEye.y - altitude(map);
    mEye.y = std::max(mEye.y, ground + mClearance);
}

void FlyCamera::update(double dt, const FlyInput& in, const terrain::Heightmap& map) {
    if (!(dt > 0.0) || !std::isfinite(dt)) return;
    mSpeed = std::clamp(mSpeed * std::pow(1.25, in.scroll), 0.1, 1e6);
    mYaw += in.look.x * kLookRadians;
    mPitch = std::clamp(mPitch - in.look.y * kLookRadians, -kMaxPitch, kMaxPitch);
    const glm::dvec3 f = forward();
    const glm::dvec3 right = glm::normalize(glm::cross(f, glm::dvec3(0.0, 1.0, 0.0)));
    glm::dvec3 move(0.0);
    move += f * double(in.forward - in.back);
    move += right * double(in.right - in.left);
    move.y += double(in.up - in.down);
    if (glm::length(move) > 0.0) mEye += glm::normalize(move) * mSpeed * (in.fast ? 4.0 : 1.0) * dt;
    keepAboveGround(map);
}

void FlyCamera::setPose(const glm::dvec3& eye, const glm::dvec3& target, const terrain::Heightmap& map) {
    *this = FlyCamera(eye, target, mSpeed);
    keepAboveGround(map);
}

}  // namespace tessera::fly
