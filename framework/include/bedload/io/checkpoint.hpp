// Checkpoint files: the whole state of a run at a step boundary in one HDF5
// file, written atomically (FILE.tmp, flushed to disk, renamed over FILE), so
// a kill at any moment leaves the previous checkpoint whole.
//
// Layout: /checkpoint/ (format, version, git revision, status, message,
// step, time, threads, seed, resolved workflow and summary as JSON) and
// /nodes/<node>/state, /nodes/<node>/ports/<port> written by the nodes and
// the data they provide; /checksum, written last, is the FNV-1a
// checksum of every other dataset's path and bytes (core/checksum.hpp).
// Opening checks the format, the checksum (reading the whole file) and the
// program version, and refuses a damaged file, each with a CheckpointError
// naming the file.
// A restart needs the build that wrote the file; a branch (a new run from
// the state) reads the state of another build too.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "bedload/core/export.hpp"
#include "bedload/io/state_archive.hpp"

namespace bedload {

inline constexpr std::int64_t kCheckpointFormat = 2;

struct BEDLOAD_API CheckpointHeader {
  std::string version, git_revision;
  bool failed = false;  // written when the run failed: for inspection, not for restarting
  std::string message;  // the failure, when failed
  std::int64_t step = 0;  // the next step to run
  double time = 0.0;
  std::int64_t threads = 1;
  std::uint64_t seed = 0;
  nlohmann::json workflow;  // resolved
  nlohmann::json summary;   // the run's summary so far
};

// Writes `file` atomically; `body` writes the state under the root group.
BEDLOAD_API void writeCheckpoint(const std::filesystem::path& file, const CheckpointHeader& header,
                                 const std::function<void(const StateWriter&)>& body);

enum class BuildMatch { Required, Any };

class BEDLOAD_API CheckpointFile {
 public:
  // Opens and checks the header; throws CheckpointError when the file is not
  // a readable checkpoint or is of another format, or (BuildMatch::Required)
  // of another program version.
  explicit CheckpointFile(const std::filesystem::path& file, BuildMatch build = BuildMatch::Required);
  bool sameBuild() const;
  const CheckpointHeader& header() const { return header_; }
  const std::filesystem::path& file() const { return file_; }
  StateReader root() const;

 private:
  std::filesystem::path file_;
  std::shared_ptr<std::int64_t> handle_;
  CheckpointHeader header_;
};

// The checkpoint named by `--restart DIR_OR_FILE`: DIR/checkpoint.h5 for a run folder.
BEDLOAD_API std::filesystem::path checkpointPath(const std::filesystem::path& dir_or_file);

}  // namespace bedload
