#include "bedload/core/plugin_api.hpp"
#include "particle_snapshots.hpp"

BEDLOAD_PLUGIN("post_particle_snapshots", "1.0.0", bedload::plugins::registerParticleSnapshots)
