// The size and cost of a scene before a run allocates it, from the nodes'
// plans (Node::plannedSize) and figures measured on this code (one Debian 12
// core, Release; docs/running.md, "Scene size"):
//     memory = 24 MB + particles * (2.0 kB + 0.5 kB per thread beyond the first)
//              (peak RSS: 25 MB for 1,573 grains and 50 MB for 14,155 on one
//              thread, 56 MB for 14,155 on two)
//     wall   = steps * (1.85e-4 s + particles / (1.3e7 per second per thread))
//              (the line through the time loops of the monodisperse reference,
//              2,228 grains at 0.36 ms a step, and the N_l = 0.5 bed, 17,807
//              grains at 1.57 ms, of validation/paper/row: 30 d_s box, 800 cells)
// `check` prints the estimate; `check` and `run` refuse a scene whose memory
// exceeds the machine's (or --max-memory), naming the figures.
#pragma once

#include <string>

#include "bedload/core/export.hpp"
#include "bedload/workflow/workflow.hpp"

namespace bedload {

struct BEDLOAD_API SceneEstimate {
  double particles = 0.0, fluid_cells = 0.0;
  double bytes = 0.0;         // peak resident memory
  double steps = 0.0;
  double wall_seconds = 0.0;  // of the time loop
  std::string largest;        // the component that plans the most particles ("" if none)

  // "2.23e+03 particles, 300 fluid cells, about 31 MB; 1.02e+06 steps, about 13 min on 1 thread"
  std::string describe(int threads) const;
};

// `speed_factor`: how much faster than the figures above this build runs here (measured runs over the estimate).
BEDLOAD_API SceneEstimate estimateScene(const Workflow& workflow, int threads, double end_time,
                                        double speed_factor = 1.0);
// The figures' wall time of one step of `particles` grains on `threads` threads.
BEDLOAD_API double wallSecondsPerStep(double particles, int threads);
// Physical memory of this machine (bytes).
BEDLOAD_API double physicalMemoryBytes();
// "31 MB", "1.8 GB", "370 GB".
BEDLOAD_API std::string formatBytes(double bytes);

}  // namespace bedload
