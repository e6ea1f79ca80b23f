// The lock file of run folders and cached beds (process_lock.hpp).
//  - A held lock refuses a second taker (in the same process too: flock is
//    per open file), which learns the holder's host, pid and what it does.
//  - Letting go removes the file; the next taker gets it.
//  - A holder killed without letting go (a child process that _exits) leaves
//    its file but not its lock: the next taker takes it over and is told
//    whose it was; holderOf says nobody holds it.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>

#include "bedload/io/process_lock.hpp"
#include "support/temp_files.hpp"

namespace bedload {
namespace {

TEST(ProcessLock, ASecondTakerLearnsWhoHoldsIt) {
  test::TempDir dir;
  const auto file = dir.path() / ".bedload.lock";
  auto first = ProcessLock::acquire(file, "the first run");
  ASSERT_TRUE(std::holds_alternative<ProcessLock>(first));
  const auto second = ProcessLock::acquire(file, "the second run");
  ASSERT_TRUE(std::holds_alternative<LockHolder>(second));
  const LockHolder& holder = std::get<LockHolder>(second);
  EXPECT_EQ(holder.pid, ::getpid());
  EXPECT_EQ(holder.what, "the first run");
  EXPECT_NE(holder.describe().find("the first run (pid " + std::to_string(::getpid()) + " on host "), std::string::npos);
  ASSERT_TRUE(ProcessLock::holderOf(file).has_value());
  EXPECT_EQ(ProcessLock::holderOf(file)->what, "the first run");
}

TEST(ProcessLock, LettingGoRemovesTheFile) {
  test::TempDir dir;
  const auto file = dir.path() / ".bedload.lock";
  { auto lock = ProcessLock::acquire(file, "a run"); }
  EXPECT_FALSE(std::filesystem::exists(file));
  EXPECT_FALSE(ProcessLock::holderOf(file).has_value());
  auto again = ProcessLock::acquire(file, "the next run");
  ASSERT_TRUE(std::holds_alternative<ProcessLock>(again));
  EXPECT_FALSE(std::get<ProcessLock>(again).previousHolder().has_value());
}

TEST(ProcessLock, AKilledHoldersFileIsTakenOver) {
  test::TempDir dir;
  const auto file = dir.path() / ".bedload.lock";
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    auto lock = ProcessLock::acquire(file, "a run that is killed");
    ::_exit(std::holds_alternative<ProcessLock>(lock) ? 0 : 1);  // no destructor: the file stays
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  ASSERT_TRUE(std::filesystem::exists(file));
  EXPECT_FALSE(ProcessLock::holderOf(file).has_value());  // the kernel let go of it
  auto taken = ProcessLock::acquire(file, "the next run");
  ASSERT_TRUE(std::holds_alternative<ProcessLock>(taken));
  const auto& previous = std::get<ProcessLock>(taken).previousHolder();
  ASSERT_TRUE(previous.has_value());
  EXPECT_EQ(previous->pid, child);
  EXPECT_EQ(previous->what, "a run that is killed");
}

}  // namespace
}  // namespace bedload
