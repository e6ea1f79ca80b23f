// `bedload campaign FILE --emit-slurm DIR`: the campaign as a SLURM job array,
// for clusters where arrays suit better than one MPI job. Written:
//   DIR/cases/<case>.yaml  one workflow per case: `extends:` the campaign's
//                          workflow, with the case's parameter values as defaults;
//   DIR/campaign.slurm     the array, task k runs case k:
//                            bedload run DIR/cases/<case>.yaml --out OUT/cases/<case>
//                              --resume --checkpoint-every S [--set COMPONENT.PARAM=V ...]
//                          (component overrides cannot go in a derived workflow);
//                          a completed case exits at once and an unfinished one
//                          continues from its checkpoint, so resubmitting the
//                          array finishes the campaign;
//   DIR/collect.slurm      `bedload campaign FILE --out OUT --collect`: the table;
//   DIR/submit.sh          submits the array, then collect.slurm once it has ended;
//   DIR/logs/              the jobs' output.
// Paths in the scripts are absolute, so they run from any folder. The case
// folders are the ones `bedload campaign FILE --out OUT` uses, so a campaign
// can move between the array, mpirun and one machine.
#pragma once

#include <filesystem>

#include "campaign.hpp"
#include "campaign_spec.hpp"

namespace bedload::app {

int emitSlurm(const CampaignSpec& spec, const CampaignArguments& arguments, const std::filesystem::path& out);

}  // namespace bedload::app
