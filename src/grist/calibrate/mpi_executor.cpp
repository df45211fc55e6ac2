#include "grist/calibrate/mpi_executor.hpp"

#include <fmt/format.h>
#include <mpi.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <climits>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "grist/core/error.hpp"
#include "grist/io/atomic_file.hpp"
#include "grist/io/binary_stream.hpp"
#include "grist/io/folder_bundle.hpp"
#include "grist/io/process_pool.hpp"
#include "grist/io/stop_signals.hpp"

namespace grist::calibrate {

namespace fs = std::filesystem;

namespace {

enum Tag : int { kJob = 1, kResult = 2, kStop = 3, kStopped = 4 };
constexpr useconds_t kPollMicroseconds = 20000;


void sendBytes(const std::string& bytes, int to, int tag) {
  if (bytes.size() > static_cast<std::size_t>(INT_MAX))
    throw RunError(fmt::format("a message of {} bytes for rank {}: MPI counts stop at 2 GiB (a run's output folder "
                               "that large cannot come back from a worker)",
                               bytes.size(), to));
  MPI_Send(bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, to, tag, MPI_COMM_WORLD);
}

/// Receives the message that MPI_Iprobe found.
std::string receiveBytes(const MPI_Status& probed) {
  int count = 0;
  MPI_Get_count(&probed, MPI_BYTE, &count);
  std::string bytes(static_cast<std::size_t>(count), '\0');
  MPI_Recv(bytes.data(), count, MPI_BYTE, probed.MPI_SOURCE, probed.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return bytes;
}

bool probe(int from, int tag, MPI_Status& status) {
  int flag = 0;
  MPI_Iprobe(from, tag, MPI_COMM_WORLD, &flag, &status);
  return flag != 0;
}

}  // namespace

MpiSession::MpiSession() {
  MPI_Init(nullptr, nullptr);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  stopped_.assign(static_cast<std::size_t>(size_), false);
  answering_.assign(static_cast<std::size_t>(size_), false);
}

void MpiSession::stopWorker(int r) {
  if (stopped_[static_cast<std::size_t>(r)]) return;
  MPI_Send(nullptr, 0, MPI_BYTE, r, kStop, MPI_COMM_WORLD);
  stopped_[static_cast<std::size_t>(r)] = true;
  answering_[static_cast<std::size_t>(r)] = true;
}

void MpiSession::awaitStopped(const std::function<void(int, const std::string&)>& onResult) {
  for (;;) {
    bool any = false;
    for (bool a : answering_) any = any || a;
    if (!any) return;
    MPI_Status st;
    if (!probe(MPI_ANY_SOURCE, MPI_ANY_TAG, st)) {
      ::usleep(kPollMicroseconds);
      continue;
    }
    const std::string bytes = receiveBytes(st);
    if (st.MPI_TAG == kStopped) answering_[static_cast<std::size_t>(st.MPI_SOURCE)] = false;
    else if (st.MPI_TAG == kResult && onResult) onResult(st.MPI_SOURCE, bytes);
  }
}

MpiSession::~MpiSession() {
  if (rank_ == 0) {
    for (int r = 1; r < size_; ++r) stopWorker(r);
    awaitStopped({});  // a worker blocked sending a result it finished would never reach MPI_Finalize
  }
  MPI_Finalize();
}

bool MpiRunExecutor::execute(const std::vector<RunRequest>& runs,
                             const std::function<bool(std::size_t, const RunOutcome&)>& onDone) {
  const StopSignals signals;

  constexpr std::size_t kIdle = static_cast<std::size_t>(-1);
  std::vector<std::size_t> busy(static_cast<std::size_t>(session_.size()), kIdle);  // run index per rank
  std::size_t next = 0;
  // A result: its files into the run's folder, then onDone.
  const auto take = [&](int from, const std::string& bytes, std::size_t k) {
    const std::string what = fmt::format("the result of run {} from MPI rank {}", runs[k].folder.filename().string(), from);
    BinaryReader rd(bytes.data(), bytes.size(), what);
    RunOutcome e;
    e.ok = rd.pod<std::uint8_t>() != 0;
    e.description = rd.str();
    e.seconds = rd.pod<double>();
    e.afterStop = rd.pod<std::uint8_t>() != 0;
    if (rd.pod<std::uint8_t>() != 0) session_.markStopped(from);  // it quit after a signal of its own
    unpackFolder(rd.str(), runs[k].folder, what);
    return onDone(k, e);
  };
  // Stops the busy workers and waits for each to say so; a run that
  // finished meanwhile is stored, one stopped is run again on --resume.
  const auto stopBusy = [&] {
    for (int r = 1; r < session_.size(); ++r)
      if (busy[static_cast<std::size_t>(r)] != kIdle) session_.stopWorker(r);
    session_.awaitStopped([&](int from, const std::string& bytes) {
      const std::size_t k = busy[static_cast<std::size_t>(from)];
      busy[static_cast<std::size_t>(from)] = kIdle;
      if (k != kIdle) take(from, bytes, k);
    });
    std::fill(busy.begin(), busy.end(), kIdle);
  };
  for (;;) {
    if (StopSignals::requested()) {
      // Named here because a worker that died makes mpirun SIGTERM rank 0:
      // this line says which run that worker had.
      for (int r = 1; r < session_.size(); ++r)
        if (busy[static_cast<std::size_t>(r)] != kIdle)
          std::fprintf(stderr, "calibrate: stopping; run %s was on rank %d\n",
                       runs[busy[static_cast<std::size_t>(r)]].folder.filename().c_str(), r);
      stopBusy();
      return true;
    }
    for (int r = 1; r < session_.size() && next < runs.size(); ++r) {
      if (busy[static_cast<std::size_t>(r)] != kIdle || session_.workerStopped(r)) continue;
      BinaryWriter w;
      w.str(runs[next].folder.filename().string());
      w.str(runs[next].scenarioYaml);
      w.pod<std::uint64_t>(runs[next].seed);
      w.str(threads_);
      sendBytes(w.bytes(), r, kJob);
      busy[static_cast<std::size_t>(r)] = next++;
    }
    bool anyBusy = false;
    for (std::size_t k : busy) anyBusy = anyBusy || k != kIdle;
    if (!anyBusy) break;
    MPI_Status st;
    if (!probe(MPI_ANY_SOURCE, kResult, st)) {
      ::usleep(kPollMicroseconds);
      continue;
    }
    const int from = st.MPI_SOURCE;
    const std::string bytes = receiveBytes(st);
    const std::size_t k = busy[static_cast<std::size_t>(from)];
    busy[static_cast<std::size_t>(from)] = kIdle;
    if (k != kIdle && !take(from, bytes, k)) {
      stopBusy();
      next = runs.size();  // no new run, as the local pool
    }
  }
  return false;
}

int runMpiWorker(const std::string& argv0) {
  for (;;) {
    MPI_Status st;
    if (!probe(0, MPI_ANY_TAG, st)) {
      ::usleep(kPollMicroseconds);
      continue;
    }
    const std::string bytes = receiveBytes(st);
    if (st.MPI_TAG == kStop) {
      MPI_Send(nullptr, 0, MPI_BYTE, 0, kStopped, MPI_COMM_WORLD);
      return 0;
    }
    BinaryReader rd(bytes.data(), bytes.size(), "a job from MPI rank 0");
    const std::string name = rd.str(), yaml = rd.str();
    const auto seed = rd.pod<std::uint64_t>();
    const std::string threads = rd.str();

    // A private folder: the machines share no file system, and two ranks
    // on one machine must not meet.
    const char* tmpdir = std::getenv("TMPDIR");
    std::string templ = (fs::path(tmpdir && *tmpdir ? tmpdir : "/tmp") / ("grist-" + name + "-XXXXXX")).string();
    RunOutcome e;
    bool stopMessage = false, signalled = false;
    std::string files;  // none after a signal: a short message does not block (MPI sends it eagerly)
    if (::mkdtemp(templ.data()) == nullptr) {
      e.description = fmt::format("no temporary folder {} on the worker: {}", templ, std::strerror(errno));
    } else {
      const fs::path dir = templ;
      try {
        writeFileAtomic(dir / "scenario.yaml", yaml);
        const PoolOutcome out = runProcesses(
            {{runArguments(argv0, dir, seed, threads), dir / "console.log"}}, 1,
            [&](std::size_t, const ProcessExit& x) {
              e = {x.ok, x.description, x.seconds, x.afterStop};
              return true;
            },
            [&] {
              MPI_Status s;
              if (!probe(0, kStop, s)) return false;
              receiveBytes(s);
              return stopMessage = true;
            });
        signalled = out.interrupted;
        if (!signalled && !stopMessage) files = packFolder(dir);
      } catch (const std::exception& x) {
        e = {false, fmt::format("on the worker: {}", x.what()), 0, false};
      }
      std::error_code ec;
      fs::remove_all(dir, ec);
    }
    if (stopMessage) {  // rank 0 asked: the stopped run is not sent, it reruns on --resume
      MPI_Send(nullptr, 0, MPI_BYTE, 0, kStopped, MPI_COMM_WORLD);
      return 0;
    }
    BinaryWriter w;
    w.pod<std::uint8_t>(e.ok ? 1 : 0);
    w.str(e.description);
    w.pod<double>(e.seconds);
    w.pod<std::uint8_t>(e.afterStop ? 1 : 0);
    w.pod<std::uint8_t>(signalled ? 1 : 0);
    if (files.empty()) {  // no folder, or it could not be read: a bundle of no files
      BinaryWriter none;
      none.pod<std::uint64_t>(0);
      files = none.bytes();
    }
    w.str(files);
    sendBytes(w.bytes(), 0, kResult);
    if (signalled) {  // SIGINT/SIGTERM on this rank: its run told rank 0 it was stopped; quit
      MPI_Send(nullptr, 0, MPI_BYTE, 0, kStopped, MPI_COMM_WORLD);  // for rank 0 if it is waiting in awaitStopped
      return 0;
    }
  }
}

}  // namespace grist::calibrate
