// KHR_debug output: a synchronous callback that prints errors and counts them for tests.
#pragma once

namespace tessera::gl {

/// Turns on synchronous debug output for the current context.
void enableDebugOutput();
/// GL errors reported through the callback since start (or since the last reset).
int debugErrorCount();
void resetDebugErrorCount();

}  // namespace tessera::gl
