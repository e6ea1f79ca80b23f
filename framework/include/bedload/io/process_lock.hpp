// A lock file that says which process holds a run folder or a file being
// made, so that two runs (or campaigns) never work in the same folder at once,
// two runs never settle the same cached bed twice at once, and the second
// says what the first is doing.
//
// The lock is flock(2) on the file, which the kernel releases when its holder
// ends in any way (SIGKILL included), so a dead holder never blocks anyone;
// the file's text (host, pid, start time, what it is doing) is for the
// message. The holder removes the file when it lets go; a file left by a
// killed holder is unlocked and the next taker takes it over (and says whose
// it was). A taker checks that the file it locked is still the one at the
// path (a releasing holder may have removed it meanwhile) and retries if not.
// The descriptor is close-on-exec: a child process never inherits the lock.
// On NFS, flock needs a server that supports locks (NFSv4 does).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <variant>

#include "bedload/core/export.hpp"

namespace bedload {

// Who holds a lock, as its file says.
struct BEDLOAD_API LockHolder {
  std::string host, what;
  std::int64_t pid = 0;
  std::string since;  // local time the lock was taken, "YYYY-MM-DD HH:MM:SS"

  // "bedload run quickstart.yaml (pid 1234 on host node1, since 2026-12-17 10:11:02)"
  std::string describe() const;
};

class BEDLOAD_API ProcessLock {
 public:
  // Takes `file` for this process, saying `what` it does; or, when a live
  // process holds it, returns that holder. Throws std::system_error when the
  // file cannot be created.
  static std::variant<ProcessLock, LockHolder> acquire(const std::filesystem::path& file, const std::string& what);
  // The live holder of `file`, or nothing (no file, or a file nobody holds).
  static std::optional<LockHolder> holderOf(const std::filesystem::path& file);

  ProcessLock(ProcessLock&& other) noexcept;
  ProcessLock& operator=(ProcessLock&& other) noexcept;
  ProcessLock(const ProcessLock&) = delete;
  ProcessLock& operator=(const ProcessLock&) = delete;
  ~ProcessLock();

  // The holder whose file this lock took over (it ended without letting go), if any.
  const std::optional<LockHolder>& previousHolder() const { return previous_; }

 private:
  ProcessLock(std::filesystem::path file, int descriptor, std::optional<LockHolder> previous);
  void release() noexcept;

  std::filesystem::path file_;
  int descriptor_ = -1;
  std::optional<LockHolder> previous_;
};

}  // namespace bedload
