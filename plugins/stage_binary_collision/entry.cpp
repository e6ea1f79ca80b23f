#include "bedload/core/plugin_api.hpp"
#include "collision_probe.hpp"
#include "sphere_pair.hpp"

namespace {

void registerBinaryCollision(bedload::Registrar& registrar) {
  bedload::plugins::registerSpherePair(registrar);
  bedload::plugins::registerCollisionProbe(registrar);
}

}  // namespace

BEDLOAD_PLUGIN("stage_binary_collision", "1.0.0", registerBinaryCollision)
