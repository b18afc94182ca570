// libFuzzer target: the flight-path parser on arbitrary text, and playback of what it accepts.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "engine/bench/FlightPath.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    const auto flight = tessera::bench::FlightPath::parse(text, "fuzz.flight");
    if (flight) {
        // An accepted flight plays back finite poses everywhere, and round-trips.
        const auto& f = flight.value();
        for (int i = 0; i <= 16; ++i) {
            const auto k = f.at(f.start() + f.duration() * i / 16.0);
            if (!std::isfinite(k.eye.x + k.eye.y + k.eye.z + k.target.x + k.target.y + k.target.z)) __builtin_trap();
        }
        if (!tessera::bench::FlightPath::parse(f.serialize(), "again")) __builtin_trap();
    }
    return 0;
}
