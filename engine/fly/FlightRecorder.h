// Records a flown camera as keyframes in the flight-path format the benchmark reads.
#pragma once

#include <vector>

#include "engine/bench/FlightPath.h"

namespace tessera::fly {

class FlightRecorder {
public:
    /// A keyframe at most every `interval` seconds of flight time.
    explicit FlightRecorder(double interval = 0.5) : mInterval(interval) {}
    void add(double time, const glm::dvec3& eye, const glm::dvec3& target);
    /// The recording so far; FileCorrupt when fewer than two keyframes were taken.
    core::Result<bench::FlightPath> path(const std::string& name) const;

private:
    double mInterval;
    std::vector<bench::Keyframe> mKeys;
};

}  // namespace tessera::fly
