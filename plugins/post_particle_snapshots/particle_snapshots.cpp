#include "particle_snapshots.hpp"

#include <spdlog/spdlog.h>

#include <cstdint>
#include <cstring>
#include <fstream>

#include "bedload/io/state_archive.hpp"
#include "bedload/runtime/run_context.hpp"

namespace bedload::plugins {

namespace {

std::string base64(const std::vector<unsigned char>& bytes) {
  static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string text;
  text.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::uint32_t a = bytes[i], b = i + 1 < bytes.size() ? bytes[i + 1] : 0, c = i + 2 < bytes.size() ? bytes[i + 2] : 0;
    const std::uint32_t triple = (a << 16) | (b << 8) | c;
    text += kAlphabet[(triple >> 18) & 63];
    text += kAlphabet[(triple >> 12) & 63];
    text += i + 1 < bytes.size() ? kAlphabet[(triple >> 6) & 63] : '=';
    text += i + 2 < bytes.size() ? kAlphabet[triple & 63] : '=';
  }
  return text;
}

// A VTK XML "binary" DataArray body: the UInt64 byte count, then the values, base64 together.
template <class T>
std::string encoded(const std::vector<T>& values) {
  const std::uint64_t size = values.size() * sizeof(T);
  std::vector<unsigned char> bytes(sizeof(size) + size);
  std::memcpy(bytes.data(), &size, sizeof(size));
  if (size > 0) std::memcpy(bytes.data() + sizeof(size), values.data(), size);
  return base64(bytes);
}

template <class T>
void dataArray(std::ostream& out, const char* type, const char* name, int components, const std::vector<T>& values) {
  out << "<DataArray type=\"" << type << "\" Name=\"" << name << "\" NumberOfComponents=\"" << components
      << "\" format=\"binary\">" << encoded(values) << "</DataArray>\n";
}

}  // namespace

ParamDecl ParticleSnapshots::validParams() {
  ParamDecl decl("Particle snapshots for ParaView: VTU files with a .pvd time index");
  decl.addDouble("interval", "simulated time between snapshots").unit("s").defaultValue(0.1).greaterThan(0.0);
  decl.addString("folder", "folder in the run directory").defaultValue(std::string("snapshots"));
  decl.addBool("include_fixed", "also write the fixed spheres of the rough bottom").defaultValue(true);
  return decl;
}

namespace {

std::string snapshotName(std::size_t index) { return fmt::format("particles_{:05d}.vtu", index); }

}  // namespace

Ports ParticleSnapshots::ports() { return Ports().input<Particles>("particles", "the spheres"); }

ParticleSnapshots::ParticleSnapshots(const ParamSet& params)
    : interval_(params.getDouble("interval")),
      include_fixed_(params.getBool("include_fixed")),
      folder_(params.getString("folder")) {}

void ParticleSnapshots::initialize(RunContext& context) {
  folder_ = context.runDirectory() / folder_;
  std::filesystem::create_directories(folder_);
  next_time_ = context.time();
}

void ParticleSnapshots::execute(RunContext& context) {
  if (context.time() + 1e-9 * interval_ < next_time_) return;
  const std::string file = snapshotName(written_.size());
  writeVtu(input<Particles>("particles"), include_fixed_, folder_ / file);
  written_.emplace_back(context.time(), file);
  writeIndex();
  next_time_ = context.time() + interval_;
}

void ParticleSnapshots::saveState(const StateWriter& out) const {
  std::vector<double> times;
  for (const auto& [time, file] : written_) times.push_back(time);
  out.put("times", times);
  out.put("next_time", next_time_);
}

void ParticleSnapshots::restoreState(const StateReader& in, RunContext&) {
  std::vector<double> times;
  in.get("times", times);
  written_.clear();  // a branch's new folder holds none of the snapshots its checkpoint's run wrote
  for (const double time : times) {
    const std::string file = snapshotName(written_.size());
    if (std::filesystem::exists(folder_ / file)) written_.emplace_back(time, file);
  }
  next_time_ = in.getDouble("next_time");
  writeIndex();
}

void ParticleSnapshots::finalize(RunContext& context) {
  context.summary()["snapshots"] = (folder_ / "particles.pvd").string();
  context.summary()["snapshot_count"] = written_.size();
}

void ParticleSnapshots::writeVtu(const Particles& p, bool include_fixed, const std::filesystem::path& file) {
  std::vector<double> points, velocity, diameter;
  std::vector<std::int32_t> class_index;
  std::vector<std::int64_t> id, connectivity, offsets;
  std::vector<std::uint8_t> fixed, cell_types;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.fixed[i] != 0 && !include_fixed) continue;
    const auto c = static_cast<Eigen::Index>(i);
    for (int axis = 0; axis < 3; ++axis) {
      points.push_back(p.position(axis, c));
      velocity.push_back(p.velocity(axis, c));
    }
    diameter.push_back(2.0 * p.radius[i]);
    class_index.push_back(p.class_index[i]);
    id.push_back(static_cast<std::int64_t>(p.id[i]));
    fixed.push_back(p.fixed[i] != 0 ? 1 : 0);
    connectivity.push_back(static_cast<std::int64_t>(diameter.size() - 1));
    offsets.push_back(static_cast<std::int64_t>(diameter.size()));
    cell_types.push_back(1);  // VTK_VERTEX
  }
  std::ofstream out(file);
  out << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
      << "<UnstructuredGrid>\n<FieldData>\n";
  for (std::size_t k = 0; k < p.classes.size(); ++k)
    out << "<Array type=\"String\" Name=\"class_" << k << "\" NumberOfTuples=\"1\" format=\"ascii\">"
        << p.classes[k].name << "</Array>\n";
  out << "</FieldData>\n<Piece NumberOfPoints=\"" << diameter.size() << "\" NumberOfCells=\"" << diameter.size() << "\">\n"
      << "<Points>\n";
  dataArray(out, "Float64", "position", 3, points);
  out << "</Points>\n<PointData Scalars=\"class\" Vectors=\"velocity\">\n";
  dataArray(out, "Float64", "velocity", 3, velocity);
  dataArray(out, "Float64", "diameter", 1, diameter);
  dataArray(out, "Int32", "class", 1, class_index);
  dataArray(out, "Int64", "id", 1, id);
  dataArray(out, "UInt8", "fixed", 1, fixed);
  out << "</PointData>\n<Cells>\n";
  dataArray(out, "Int64", "connectivity", 1, connectivity);
  dataArray(out, "Int64", "offsets", 1, offsets);
  dataArray(out, "UInt8", "types", 1, cell_types);
  out << "</Cells>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
  if (!out) throw std::runtime_error("cannot write the snapshot " + file.string());
}

void ParticleSnapshots::writeIndex() const {
  const auto index = folder_ / "particles.pvd", temporary = folder_ / "particles.pvd.tmp";
  {
    std::ofstream out(temporary);
    out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"1.0\">\n<Collection>\n";
    for (const auto& [time, file] : written_)
      out << fmt::format("<DataSet timestep=\"{:.9g}\" part=\"0\" file=\"{}\"/>\n", time, file);
    out << "</Collection>\n</VTKFile>\n";
  }
  std::filesystem::rename(temporary, index);
}

void registerParticleSnapshots(Registrar& registrar) { registerType<ParticleSnapshots>(registrar); }

}  // namespace bedload::plugins
