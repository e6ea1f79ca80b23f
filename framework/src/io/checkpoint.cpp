#include "bedload/io/checkpoint.hpp"

#include <fcntl.h>
#include <hdf5.h>
#include <unistd.h>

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
