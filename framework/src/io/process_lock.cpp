#include "bedload/io/process_lock.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <ctime>
#include <sstream>
#include <system_error>

namespace bedload {

namespace {

std::string hostName() {
  char name[256] = {};
  if (::gethostname(name, sizeof(name) - 1) != 0) return "unknown";
  return name;
}

std::string localTimeNow() {
  const std::time_t now = std::time(nullptr);
  std::tm local{};
  ::localtime_r(&now, &local);
  char text[32] = {};
  std::strftime(text, sizeof(text), "%Y-%m-%d %H:%M:%S", &local);
  return text;
}

// The holder written in the file open at `descriptor` (empty fields for an empty file).
LockHolder readHolder(int descriptor) {
  std::string text(4096, '\0');
  const ssize_t length = ::pread(descriptor, text.data(), text.size(), 0);
  text.resize(length > 0 ? static_cast<std::size_t>(length) : 0);
  LockHolder holder;
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    const auto equals = line.find('=');
    if (equals == std::string::npos) continue;
    const std::string key = line.substr(0, equals), value = line.substr(equals + 1);
    if (key == "host") holder.host = value;
    else if (key == "pid") holder.pid = std::atoll(value.c_str());
    else if (key == "since") holder.since = value;
    else if (key == "what") holder.what = value;
  }
  return holder;
}

void writeHolder(int descriptor, const std::string& what) {
  const std::string text =
      fmt::format("host={}\npid={}\nsince={}\nwhat={}\n", hostName(), ::getpid(), localTimeNow(), what);
  if (::ftruncate(descriptor, 0) != 0 || ::pwrite(descriptor, text.data(), text.size(), 0) < 0)
    throw std::system_error(errno, std::generic_category(), "cannot write the lock file");
}

// Whether `descriptor` is still the file at `file` (not removed or replaced since it was opened).
bool stillAtPath(int descriptor, const std::filesystem::path& file) {
  struct stat opened {}, current {};
  return ::fstat(descriptor, &opened) == 0 && ::stat(file.c_str(), &current) == 0 && opened.st_ino == current.st_ino &&
         opened.st_dev == current.st_dev;
}

}  // namespace

std::string LockHolder::describe() const {
  return fmt::format("{} (pid {} on host {}, since {})", what.empty() ? "a bedload process" : what, pid,
                     host.empty() ? "?" : host, since.empty() ? "?" : since);
}

std::variant<ProcessLock, LockHolder> ProcessLock::acquire(const std::filesystem::path& file, const std::string& what) {
  while (true) {
    const int descriptor = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (descriptor < 0)
      throw std::system_error(errno, std::generic_category(), "cannot create the lock file " + file.string());
    if (::flock(descriptor, LOCK_EX | LOCK_NB) != 0) {
      const int error = errno;
      LockHolder holder = readHolder(descriptor);
      ::close(descriptor);
      if (error == EWOULDBLOCK) return holder;
      throw std::system_error(error, std::generic_category(), "cannot lock " + file.string());
    }
    if (!stillAtPath(descriptor, file)) {  // its holder removed it as we opened it: lock the new one
      ::close(descriptor);
      continue;
    }
    LockHolder previous = readHolder(descriptor);
    writeHolder(descriptor, what);
    return ProcessLock(file, descriptor, previous.pid != 0 ? std::optional(previous) : std::nullopt);
  }
}

std::optional<LockHolder> ProcessLock::holderOf(const std::filesystem::path& file) {
  const int descriptor = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (descriptor < 0) return std::nullopt;
  std::optional<LockHolder> holder;
  if (::flock(descriptor, LOCK_SH | LOCK_NB) != 0) holder = readHolder(descriptor);
  ::close(descriptor);  // also lets go of the shared lock, if it got one
  return holder;
}

ProcessLock::ProcessLock(std::filesystem::path file, int descriptor, std::optional<LockHolder> previous)
    : file_(std::move(file)), descriptor_(descriptor), previous_(std::move(previous)) {}

ProcessLock::ProcessLock(ProcessLock&& other) noexcept
    : file_(std::move(other.file_)), descriptor_(other.descriptor_), previous_(std::move(other.previous_)) {
  other.descriptor_ = -1;
}

ProcessLock& ProcessLock::operator=(ProcessLock&& other) noexcept {
  if (this != &other) {
    release();
    file_ = std::move(other.file_);
    descriptor_ = other.descriptor_;
    previous_ = std::move(other.previous_);
    other.descriptor_ = -1;
  }
  return *this;
}

ProcessLock::~ProcessLock() { release(); }

// Removes the file while still holding it, then unlocks: a taker that opened it meanwhile finds it gone and retries.
void ProcessLock::release() noexcept {
  if (descriptor_ < 0) return;
  ::unlink(file_.c_str());
  ::close(descriptor_);
  descriptor_ = -1;
}

}  // namespace bedload
