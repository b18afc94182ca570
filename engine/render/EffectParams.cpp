// Effect parameter names, from their registries.
#include "engine/render/EffectParams.h"

namespace tessera::render {
namespace {
constexpr std::string_view kParticleKindNames[] = {TESSERA_PARTICLE_KINDS(TESSERA_REGISTRY_NAME)};
}  // namespace

std::optional<ParticleKind> parseParticleKind(std::string_view name) {
    return core::parseNamed<ParticleKind>(kParticleKindNames, name);
}
std::string particleKindNames() { return core::nameList(kParticleKindNames); }

}  // namespace tessera::render
