// vtk_snapshots (post_processor): particle snapshots that ParaView opens as a
// time series. Every `interval` of simulated time it writes
// `<folder>/particles_<n>.vtu` (VTK XML unstructured grid, one vertex per
// sphere, binary base64 arrays) with the point data velocity (m/s), diameter
// (m), class (index into the classes, named in the file's field data), id and
// fixed, and rewrites `<folder>/particles.pvd`, the index of all snapshots
// with their times (written to a temporary file and renamed, so a stopped run
// leaves a valid index of the snapshots written so far). In ParaView: open
// particles.pvd, apply a Point Gaussian (or Glyph, scale by diameter) and
// colour by class or velocity.
#pragma once

#include <filesystem>
#include <vector>

#include "bedload/core/registry.hpp"
#include "bedload/data/particles.hpp"

namespace bedload::plugins {

class ParticleSnapshots : public Node {
 public:
  static constexpr Kind kind = Kind::PostProcessor;
  static constexpr const char* type_name = "vtk_snapshots";
  static ParamDecl validParams();
  static Ports ports();
  explicit ParticleSnapshots(const ParamSet& params);

  void initialize(RunContext& context) override;
  void execute(RunContext& context) override;
  void finalize(RunContext& context) override;
  // The snapshots written so far; restoring rewrites the index to them (later files are rewritten as the run goes).
  void saveState(const StateWriter& out) const override;
  void restoreState(const StateReader& in, RunContext& context) override;

  // Writes one snapshot of `particles` to `file`.
  static void writeVtu(const Particles& particles, bool include_fixed, const std::filesystem::path& file);

 private:
  void writeIndex() const;

  double interval_, next_time_ = 0.0;
  bool include_fixed_;
  std::filesystem::path folder_;
  std::vector<std::pair<double, std::string>> written_;  // time, file name
};

void registerParticleSnapshots(Registrar& registrar);

}  // namespace bedload::plugins
