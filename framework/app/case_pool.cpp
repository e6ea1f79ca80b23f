#include "case_pool.hpp"

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <fstream>
#include <map>
#include <stdexcept>
#include <thread>

#include "commands.hpp"

namespace bedload::app {

namespace {

std::atomic<int> g_stop_signal{0};
extern "C" void onCampaignStop(int signal) { g_stop_signal = signal; }

constexpr auto kPollInterval = std::chrono::milliseconds(20);

}  // namespace

int campaignStopSignal() { return g_stop_signal.load(); }

void installCampaignStopHandlers() {
  struct sigaction action {};
  action.sa_handler = onCampaignStop;
  for (const int signal : {SIGINT, SIGTERM, SIGHUP, SIGUSR1}) sigaction(signal, &action, nullptr);
}

LocalCaseSource::LocalCaseSource(std::vector<std::size_t> pending, Report started, Report finished)
    : pending_(std::move(pending)), on_started_(std::move(started)), on_finished_(std::move(finished)) {}

std::optional<std::size_t> LocalCaseSource::next() {
  if (next_ == pending_.size()) return std::nullopt;
  const std::size_t index = pending_[next_++];
  on_started_(index, "");
  return index;
}

void LocalCaseSource::finished(std::size_t index, const std::string& outcome) { on_finished_(index, outcome); }

void runCases(CaseSource& source, const CaseLauncher& launcher, int slots) {
  std::map<pid_t, std::size_t> running;
  bool exhausted = false, signalled = false;
  while (!exhausted || !running.empty()) {
    exhausted = exhausted || campaignStopSignal() != 0;
    while (!exhausted && running.size() < static_cast<std::size_t>(slots)) {
      const auto index = source.next();
      if (index) running[launcher.start(*index)] = *index;
      else exhausted = true;
    }
    if (campaignStopSignal() != 0 && !signalled) {
      for (const auto& [child, unused] : running) kill(child, SIGTERM);  // they checkpoint and stop
      signalled = true;
    }
    source.serve();
    int status = 0;
    const pid_t pid = running.empty() ? 0 : waitpid(-1, &status, WNOHANG);
    if (pid < 0 && errno != EINTR) break;
    if (const auto it = running.find(pid); pid > 0 && it != running.end()) {
      source.finished(it->second, launcher.outcome(it->second, status));
      running.erase(it);
      continue;
    }
    std::this_thread::sleep_for(kPollInterval);
  }
  source.close();
  while (!source.othersDone()) {
    source.serve();
    std::this_thread::sleep_for(kPollInterval);
  }
}

std::string lastLine(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last;
}

std::string runOutcome(const std::filesystem::path& folder, const std::filesystem::path& log, int wait_status) {
  const int code = WIFEXITED(wait_status) ? WEXITSTATUS(wait_status) : 128 + WTERMSIG(wait_status);
  const std::string status = runStatus(folder);
  if (code == 0 && (status == "completed" || status == "interrupted")) return status;
  if (const auto holder = ProcessLock::holderOf(folderLockFile(folder)))
    return "not run: its folder is in use by " + holder->describe();
  return "failed: exit " + std::to_string(code) + ": " + lastLine(log);
}

std::filesystem::path bedloadProgram() { return std::filesystem::read_symlink("/proc/self/exe"); }

pid_t launchProcess(const std::filesystem::path& program, const std::vector<std::string>& arguments,
                    const std::filesystem::path& log) {
  std::vector<std::string> words = {program.string()};
  words.insert(words.end(), arguments.begin(), arguments.end());
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("cannot start a case: fork failed");
  if (pid == 0) {
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (getppid() != parent) _exit(127);  // the campaign died before the line above
    const int out = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (out >= 0) {
      dup2(out, 1);
      dup2(out, 2);
    }
    std::vector<char*> argv;
    for (auto& word : words) argv.push_back(word.data());
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  return pid;
}

}  // namespace bedload::app
