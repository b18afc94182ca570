// The live-object counter behind GlObject.
#include "engine/gl/GlObject.h"

namespace tessera::gl {
namespace {
std::atomic<int> gLiveObjects{0};
}

int liveObjectCount() { return gLiveObjects.load(); }
void countObject(int delta) { gLiveObjects.fetch_add(delta); }

}  // namespace tessera::gl
