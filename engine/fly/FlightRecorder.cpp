// Flight recording.
#include "engine/fly/FlightRecorder.h"

namespace tessera::fly {

void FlightRecorder::add(double time, const glm::dvec3& eye, const glm::dvec3& target) {
    if (!mKeys.empty() && time < mKeys.back().time + mInterval) return;
    mKeys.push_back({time, eye, target});
}

core::Result<bench::FlightPath> FlightRecorder::path(const std::string& name) const {
    return bench::FlightPath::fromKeyframes(mKeys, name);
}

}  // namespace tessera::fly
