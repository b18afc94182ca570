// Mesa unloads its DRI driver when the last display closes (eglTerminate, glfwTerminate); the
// driver's never-freed allocations then lose the globals that reach them, and LeakSanitizer
// reports them as leaks of an unknown module.
#pragma once

namespace tessera::gl {

/// Under the sanitizers, makes the loaded DRI drivers resident, so what they hold stays reachable;
/// otherwise does nothing. Call just before the display is closed.
void keepDriversResident();

}  // namespace tessera::gl
