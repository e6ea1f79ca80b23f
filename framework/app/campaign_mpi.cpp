#include "campaign_mpi.hpp"

#include <cstdlib>
#include <deque>
#include <stdexcept>

#ifdef BEDLOAD_HAVE_MPI
#include <mpi.h>
#endif

namespace bedload::app {

bool launchedWithManyRanks() {
  for (const char* variable : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"})
    if (const char* value = std::getenv(variable); value != nullptr && std::atoi(value) > 1) return true;
  return false;
}

#ifdef BEDLOAD_HAVE_MPI

namespace {

enum Tag : int { kRequest = 1, kAssign = 2, kDone = 3, kClosed = 4 };
constexpr long long kNoCase = -1;

// "INDEX OUTCOME" as sent with kDone.
std::string doneMessage(std::size_t index, const std::string& outcome) { return std::to_string(index) + " " + outcome; }

class Coordinator : public CaseSource {
 public:
  Coordinator(int ranks, std::vector<std::size_t> pending, RankReport started, RankReport finished)
      : pending_(pending.begin(), pending.end()), open_workers_(ranks - 1), on_started_(std::move(started)),
        on_finished_(std::move(finished)) {}

  std::optional<std::size_t> next() override { return take(0); }
  void finished(std::size_t index, const std::string& outcome) override { on_finished_(index, 0, outcome); }

  void serve() override {
    int waiting = 0;
    MPI_Status status;
    while (MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &waiting, &status) == MPI_SUCCESS && waiting)
      answer(status);
  }

  bool othersDone() const override { return open_workers_ == 0; }

 private:
  std::optional<std::size_t> take(int rank) {
    if (pending_.empty() || campaignStopSignal() != 0) return std::nullopt;
    const std::size_t index = pending_.front();
    pending_.pop_front();
    on_started_(index, rank, "");
    return index;
  }

  void answer(const MPI_Status& status) {
    int length = 0;
    MPI_Get_count(&status, MPI_CHAR, &length);
    std::string text(static_cast<std::size_t>(length), '\0');
    MPI_Recv(text.data(), length, MPI_CHAR, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (status.MPI_TAG == kRequest) {
      const auto index = take(status.MPI_SOURCE);
      long long reply = index ? static_cast<long long>(*index) : kNoCase;
      MPI_Send(&reply, 1, MPI_LONG_LONG, status.MPI_SOURCE, kAssign, MPI_COMM_WORLD);
    } else if (status.MPI_TAG == kDone) {
      const auto space = text.find(' ');
      on_finished_(std::stoull(text.substr(0, space)), status.MPI_SOURCE, text.substr(space + 1));
    } else if (status.MPI_TAG == kClosed) {
      --open_workers_;
    }
  }

  std::deque<std::size_t> pending_;
  int open_workers_;
  RankReport on_started_, on_finished_;
};

class Worker : public CaseSource {
 public:
  std::optional<std::size_t> next() override {
    if (drained_) return std::nullopt;
    char request = 0;
    MPI_Send(&request, 0, MPI_CHAR, 0, kRequest, MPI_COMM_WORLD);
    long long index = kNoCase;
    MPI_Recv(&index, 1, MPI_LONG_LONG, 0, kAssign, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    drained_ = index == kNoCase;
    if (drained_) return std::nullopt;
    return static_cast<std::size_t>(index);
  }

  void finished(std::size_t index, const std::string& outcome) override {
    const std::string text = doneMessage(index, outcome);
    MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, 0, kDone, MPI_COMM_WORLD);
  }

  void close() override {
    char closed = 0;
    MPI_Send(&closed, 0, MPI_CHAR, 0, kClosed, MPI_COMM_WORLD);
  }

 private:
  bool drained_ = false;
};

}  // namespace

MpiSession::MpiSession() {
  MPI_Init(nullptr, nullptr);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiSession::~MpiSession() { MPI_Finalize(); }

std::unique_ptr<CaseSource> mpiCaseSource(const MpiSession& session, std::vector<std::size_t> pending,
                                          RankReport started, RankReport finished) {
  if (session.rank() == 0)
    return std::make_unique<Coordinator>(session.size(), std::move(pending), std::move(started), std::move(finished));
  return std::make_unique<Worker>();
}

#else

MpiSession::MpiSession() {
  throw std::runtime_error(
      "started by an MPI launcher with several ranks, but this bedload was built without MPI, so every rank would "
      "run the whole campaign; rebuild with MPI (libopenmpi-dev) or run `bedload campaign` without mpirun");
}

MpiSession::~MpiSession() = default;

#endif

}  // namespace bedload::app
