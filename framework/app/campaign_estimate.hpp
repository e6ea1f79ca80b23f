// `bedload campaign FILE --estimate`: what the runs still to do will cost,
// before any of them starts. Each run's workflow is loaded with its case's
// values and sized as `bedload check` sizes a run (scene_estimate.hpp: a
// fixed cost per step and one per particle-step, to the end time); the speed
// is this build's, measured on the campaign's own finished runs when it has
// some written by this build (their time loops against what the figures give
// them), else the built-in figures. Printed: cases, runs (finished, to do),
// grains and steps of the runs to do, core-hours, and the wall hours on
// --threads (the core-hours over the threads the cases can use at once, and
// no less than the longest run). With target_error the end time is the
// longest a run may go: the estimate is then an upper bound. Beds still to
// settle are not counted (a settle is about 1 s of simulated time of its bed).
#pragma once

#include <filesystem>

#include "campaign_spec.hpp"

namespace bedload::app {

int estimateCampaign(const CampaignSpec& spec, const std::filesystem::path& out, int threads);

}  // namespace bedload::app
