#include "bedload/io/checkpoint.hpp"

#include <fcntl.h>
#include <hdf5.h>
#include <unistd.h>

#include <map>
#include <vector>

#include "bedload/core/checksum.hpp"
#include "bedload/version.hpp"
#include "hdf5_handles.hpp"

namespace bedload {

namespace {

void writeHeader(const StateWriter& root, const CheckpointHeader& header) {
  const StateWriter group = root.group("checkpoint");
  group.put("format", kCheckpointFormat);
  group.put("version", header.version);
  group.put("git_revision", header.git_revision);
  group.put("status", std::string(header.failed ? "failed" : "good"));
  group.put("message", header.message);
  group.put("step", header.step);
  group.put("time", header.time);
  group.put("threads", header.threads);
  group.put("seed", static_cast<std::int64_t>(header.seed));
  group.put("workflow", header.workflow.dump());
  group.put("summary", header.summary.dump());
}

CheckpointHeader readHeader(const StateReader& root, const std::filesystem::path& file) {
  const StateReader group = root.group("checkpoint");
  CheckpointHeader header;
  header.version = group.getString("version");
  header.git_revision = group.getString("git_revision");
  header.failed = group.getString("status") == "failed";
  header.message = group.getString("message");
  header.step = group.getInt("step");
  header.time = group.getDouble("time");
  header.threads = group.getInt("threads");
  header.seed = static_cast<std::uint64_t>(group.getInt("seed"));
  try {
    header.workflow = nlohmann::json::parse(group.getString("workflow"));
    header.summary = nlohmann::json::parse(group.getString("summary"));
  } catch (const nlohmann::json::exception& e) {
    throw CheckpointError("checkpoint " + file.string() + ": damaged workflow record (" + e.what() + ")");
  }
  return header;
}

constexpr const char* kChecksumPath = "/checksum";

// The checksum of every dataset of the file but the checksum itself: each
// dataset's path and bytes (in its stored type), in the order of their paths.
// Nullopt when a dataset cannot be read (a damaged file).
std::optional<std::uint64_t> contentChecksum(hid_t file) {
  struct Visit {
    std::map<std::string, std::uint64_t> datasets;
    bool readable = true;
  } visit;
  const auto each = [](hid_t root, const char* name, const H5O_info_t* info, void* data) -> herr_t {
    auto& v = *static_cast<Visit*>(data);
    if (info->type != H5O_TYPE_DATASET || "/" + std::string(name) == kChecksumPath) return 0;
    const hdf5::Handle dataset(H5Dopen2(root, name, H5P_DEFAULT), H5Dclose);
    const hdf5::Handle type(H5Dget_type(dataset.get()), H5Tclose);
    const hdf5::Handle space(H5Dget_space(dataset.get()), H5Sclose);
    const hssize_t count = H5Sget_simple_extent_npoints(space.get());
    const std::size_t size = H5Tget_size(type.get());
    if (dataset.get() < 0 || type.get() < 0 || count < 0 || size == 0 ||
        static_cast<double>(count) * static_cast<double>(size) > 1.0e11) {
      v.readable = false;
      return -1;
    }
    std::vector<char> bytes(static_cast<std::size_t>(count) * size);
    if (count > 0 && H5Dread(dataset.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, bytes.data()) < 0) {
      v.readable = false;
      return -1;
    }
    v.datasets[name] = checksumOf(bytes.data(), bytes.size(), checksumOf(name));
    return 0;
  };
  if (H5Ovisit2(file, H5_INDEX_NAME, H5_ITER_INC, each, &visit, H5O_INFO_BASIC) < 0 || !visit.readable)
    return std::nullopt;
  std::uint64_t hash = kChecksumSeed;
  for (const auto& [name, dataset_hash] : visit.datasets) hash = checksumOf(&dataset_hash, sizeof(dataset_hash), hash);
  return hash;
}

// Forces the file's data to the disk before it replaces the old checkpoint.
void syncToDisk(const std::filesystem::path& file) {
  const int descriptor = ::open(file.c_str(), O_RDONLY);
  if (descriptor < 0) throw CheckpointError("cannot reopen " + file.string() + " to sync it");
  const int status = ::fsync(descriptor);
  ::close(descriptor);
  if (status != 0) throw CheckpointError("cannot sync " + file.string() + " to disk");
}

}  // namespace

void writeCheckpoint(const std::filesystem::path& file, const CheckpointHeader& header,
                     const std::function<void(const StateWriter&)>& body) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const std::filesystem::path temporary = file.string() + ".tmp";
  try {
    const hid_t id = H5Fcreate(temporary.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    if (id < 0) throw CheckpointError("cannot create " + temporary.string());
    const StateWriter root(hdf5::sharedId(id, H5Fclose), temporary, "/");
    writeHeader(root, header);
    body(root);
    const auto checksum = contentChecksum(id);  // written last, of everything before it
    if (!checksum) throw CheckpointError("cannot read back " + temporary.string() + " for its checksum");
    root.put("checksum", static_cast<std::int64_t>(*checksum));
    if (H5Fflush(id, H5F_SCOPE_GLOBAL) < 0) throw CheckpointError("cannot flush " + temporary.string());
  } catch (...) {  // a half-written file would hold the space of a full disk
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw;
  }
  syncToDisk(temporary);
  std::filesystem::rename(temporary, file);
}

CheckpointFile::CheckpointFile(const std::filesystem::path& file, BuildMatch build) : file_(file) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  if (!std::filesystem::is_regular_file(file)) throw CheckpointError("no checkpoint at " + file.string());
  if (H5Fis_hdf5(file.c_str()) <= 0)
    throw CheckpointError("checkpoint " + file.string() + " is damaged or not an HDF5 file (truncated by a kill?)");
  const hid_t id = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (id < 0) throw CheckpointError("checkpoint " + file.string() + " cannot be opened: damaged or truncated");
  handle_ = hdf5::sharedId(id, H5Fclose);
  const StateReader top = root();
  if (!top.has("checkpoint")) throw CheckpointError(file.string() + " is an HDF5 file but not a bedload checkpoint");
  const std::int64_t format = top.group("checkpoint").getInt("format");
  if (format != kCheckpointFormat)
    throw CheckpointError("checkpoint " + file.string() + " has format " + std::to_string(format) +
                          "; this program reads format " + std::to_string(kCheckpointFormat));
  const auto checksum = contentChecksum(id);
  if (!checksum || !top.has("checksum") || static_cast<std::uint64_t>(top.getInt("checksum")) != *checksum)
    throw CheckpointError("checkpoint " + file.string() + " is damaged: " +
                          (checksum ? "its contents do not match the checksum written with them"
                                    : "a dataset cannot be read"));
  header_ = readHeader(top, file);
  if (build == BuildMatch::Required && !sameBuild())
    throw CheckpointError("checkpoint " + file.string() + " was written by bedload " + header_.version + " (" +
                          header_.git_revision + "); this is bedload " + kVersion + " (" + gitRevision() +
                          "): a restart continues bit-identically only with the same build (--branch-from starts a new run "
                          "from its state)");
}

bool CheckpointFile::sameBuild() const { return header_.version == kVersion && header_.git_revision == gitRevision(); }

StateReader CheckpointFile::root() const { return StateReader(handle_, file_, "/"); }

std::filesystem::path checkpointPath(const std::filesystem::path& dir_or_file) {
  return std::filesystem::is_directory(dir_or_file) ? dir_or_file / "checkpoint.h5" : dir_or_file;
}

}  // namespace bedload
