#include "cli/sequence_mpi.hpp"

#include "image/message_text.hpp"

#include <cstdlib>
#include <stdexcept>

#ifdef CLRASTER_HAVE_MPI
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <iostream>
#include <map>
#include <mpi.h>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <sched.h>
#include <thread>
#include <unistd.h>
#include <vector>
#endif

namespace clr::sequence {
namespace {

int env_int(const char* name, int fallback) {
  const char* v = std::getenv(name);
  return v && *v ? std::atoi(v) : fallback;
}

} // namespace

bool built_with_mpi() {
#ifdef CLRASTER_HAVE_MPI
  return true;
#else
  return false;
#endif
}

int launcher_world_size() {
  return env_int("OMPI_COMM_WORLD_SIZE", env_int("PMI_SIZE", 1));
}

bool launcher_rank_zero() {
  return env_int("OMPI_COMM_WORLD_RANK", env_int("PMI_RANK", 0)) == 0;
}

std::string claim_log_name(const Shard& shard) {
  if (shard.count == 1)
    return "claims.jsonl";
  return "claims-" + std::to_string(shard.index) + "-of-" + std::to_string(shard.count) + ".jsonl";
}

#ifndef CLRASTER_HAVE_MPI

bool run_sequence_mpi(const Scene&, const RenderOptions&, const std::string&, const SequenceOptions&, int) {
  throw std::runtime_error("this clraster was built without MPI (cmake -DCLRASTER_MPI=ON needs libopenmpi-dev): run "
                           "it without mpirun, or split the frames with --shard I/N");
}

#else

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr int kTagReady = 1; // worker -> rank 0: the last frame's manifest line ("" at first)
constexpr int kTagFrame = 2; // rank 0 -> worker: the frame to render, or kNoMoreFrames
constexpr int kNoMoreFrames = -1;
// How often a waiting rank looks for a message: MPI's blocking calls spin on
// a CPU a renderer wants; a millisecond is nothing against a frame.
constexpr auto kPollInterval = std::chrono::milliseconds(1);

void check(int code, const char* what) {
  if (code != MPI_SUCCESS)
    throw std::runtime_error(std::string("MPI: ") + what + " failed (error " + std::to_string(code) + ")");
}

// MPI for the length of a run: initialised with threads (rank 0's dispatcher
// serves requests while its main thread renders), finalised at the end.
class MpiSession {
public:
  MpiSession() {
    int provided = 0;
    check(MPI_Init_thread(nullptr, nullptr, MPI_THREAD_MULTIPLE, &provided), "MPI_Init_thread");
    if (provided < MPI_THREAD_SERIALIZED)
      throw std::runtime_error("MPI: this MPI library gives no thread support (MPI_THREAD_SERIALIZED is needed)");
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
    MPI_Comm local;
    check(MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, rank_, MPI_INFO_NULL, &local), "split");
    MPI_Comm_rank(local, &local_rank_);
    MPI_Comm_size(local, &local_size_);
    MPI_Comm_free(&local);
    char name[MPI_MAX_PROCESSOR_NAME];
    int length = 0;
    MPI_Get_processor_name(name, &length);
    host_.assign(name, std::size_t(length));
  }
  ~MpiSession() { MPI_Finalize(); }
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }
  int local_rank() const { return local_rank_; }
  int local_size() const { return local_size_; }
  const std::string& host() const { return host_; }

  // Every rank's host name, on rank 0 (empty elsewhere).
  std::vector<std::string> hosts_at_rank_zero() const {
    std::vector<char> all(rank_ == 0 ? std::size_t(size_) * MPI_MAX_PROCESSOR_NAME : 0);
    std::vector<char> mine(MPI_MAX_PROCESSOR_NAME, '\0');
    std::copy(host_.begin(), host_.end(), mine.begin());
    MPI_Gather(mine.data(), MPI_MAX_PROCESSOR_NAME, MPI_CHAR, all.data(), MPI_MAX_PROCESSOR_NAME, MPI_CHAR, 0,
               MPI_COMM_WORLD);
    std::vector<std::string> out;
    for (int r = 0; rank_ == 0 && r < size_; ++r)
      out.emplace_back(all.data() + std::size_t(r) * MPI_MAX_PROCESSOR_NAME);
    return out;
  }

private:
  int rank_ = 0, size_ = 1, local_rank_ = 0, local_size_ = 1;
  std::string host_;
};

void wait_polling(MPI_Request& request) {
  for (int done = 0;;) {
    MPI_Test(&request, &done, MPI_STATUS_IGNORE);
    if (done)
      return;
    std::this_thread::sleep_for(kPollInterval);
  }
}

std::vector<int> allowed_cpus() {
  cpu_set_t set;
  CPU_ZERO(&set);
  std::vector<int> cpus;
  if (sched_getaffinity(0, sizeof set, &set) == 0)
    for (int c = 0; c < CPU_SETSIZE; ++c)
      if (CPU_ISSET(c, &set))
        cpus.push_back(c);
  return cpus;
}

// Where this rank's PoCL workers run and how many. PoCL's own pinning
// (POCL_AFFINITY=1, which the renderer asks for alone) puts worker i on CPU
// i in every process, so two ranks would share CPU 0. A launcher that bound
// the rank (mpirun --bind-to, srun --cpu-bind) keeps its binding; an unbound
// rank gets its workers' CPUs to itself, offset by its local rank
// (docs/performance.md, section 5, measured the choices). A POCL_AFFINITY
// or POCL_MAX_PTHREAD_COUNT in the environment is the user's and kept.
// Workers: `threads`, else the CPUs of a bound rank, else its share of them.
void place_workers(const MpiSession& mpi, int threads) {
  const std::vector<int> cpus = allowed_cpus();
  const bool bound = long(cpus.size()) < sysconf(_SC_NPROCESSORS_ONLN);
  if (threads <= 0)
    threads = env_int("POCL_MAX_PTHREAD_COUNT",
                      std::max<int>(1, bound ? int(cpus.size()) : int(cpus.size()) / mpi.local_size()));
  setenv("POCL_MAX_PTHREAD_COUNT", std::to_string(threads).c_str(), 1);
  if (std::getenv("POCL_AFFINITY") || cpus.empty())
    return;
  setenv("POCL_AFFINITY", "0", 1); // workers inherit the mask set here
  if (!bound) {
    cpu_set_t set;
    CPU_ZERO(&set);
    for (int i = 0; i < threads; ++i)
      CPU_SET(cpus[std::size_t(mpi.local_rank() * threads + i) % cpus.size()], &set);
    sched_setaffinity(0, sizeof set, &set);
  }
}

// One rank's failure ends the job: the others would wait for it forever.
[[noreturn]] void abort_job(int rank, const std::string& reason) {
  std::cerr << "clraster: " << (rank ? "rank " + std::to_string(rank) + ": " : "")
            << shorten_for_message(reason, kMaxMessageChars) << std::endl;
  MPI_Abort(MPI_COMM_WORLD, 1);
  std::abort(); // MPI_Abort does not return
}

std::string utc_now() {
  const auto now = std::chrono::system_clock::now();
  const std::time_t t = std::chrono::system_clock::to_time_t(now);
  const long ms = long(std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() % 1000);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char text[64];
  std::snprintf(text, sizeof text, "%04d-%02d-%02dT%02d:%02d:%02d.%03ldZ", tm.tm_year + 1900, tm.tm_mon + 1, tm.tm_mday,
                tm.tm_hour, tm.tm_min, tm.tm_sec, ms);
  return text;
}

// Rank 0's side of the run: the frames still to hand out, the manifest and
// the claim log (one writer each) and the progress line. claim() and
// finished() are called by rank 0's renderer and by serve() for the others.
class FrameDispatcher {
public:
  FrameDispatcher(const std::vector<int>& todo, ManifestWriter& manifest, ManifestWriter& claims,
                  SequenceProgress& progress, std::vector<std::string> hosts)
      : todo_(todo), manifest_(manifest), claims_(claims), progress_(progress), hosts_(std::move(hosts)) {}

  std::optional<int> claim(int rank) {
    std::lock_guard lock(mutex_);
    if (next_ == todo_.size())
      return std::nullopt;
    const int frame = todo_[next_++];
    claims_.append_line(
        json{{"frame", frame}, {"rank", rank}, {"host", hosts_[std::size_t(rank)]}, {"time", utc_now()}}.dump());
    return frame;
  }

  void finished(const ManifestEntry& e) {
    std::lock_guard lock(mutex_);
    manifest_.append(e);
    progress_.finished(e);
  }

  // Answers the other ranks' requests until each has been told there is no
  // more (its last frame's line comes with that request), or until `stop`.
  void serve(int workers, std::stop_token stop) {
    std::vector<char> text;
    while (workers > 0 && !stop.stop_requested()) {
      int waiting = 0;
      MPI_Status status;
      MPI_Iprobe(MPI_ANY_SOURCE, kTagReady, MPI_COMM_WORLD, &waiting, &status);
      if (!waiting) {
        std::this_thread::sleep_for(kPollInterval);
        continue;
      }
      int length = 0;
      MPI_Get_count(&status, MPI_CHAR, &length);
      text.resize(std::size_t(length));
      MPI_Recv(text.data(), length, MPI_CHAR, status.MPI_SOURCE, kTagReady, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      if (length > 0)
        finished(
            parse_manifest_line(std::string(text.begin(), text.end()), "rank " + std::to_string(status.MPI_SOURCE), 1));
      const int frame = claim(status.MPI_SOURCE).value_or(kNoMoreFrames);
      MPI_Send(&frame, 1, MPI_INT, status.MPI_SOURCE, kTagFrame, MPI_COMM_WORLD);
      workers -= frame == kNoMoreFrames;
    }
  }

private:
  std::mutex mutex_;
  const std::vector<int>& todo_;
  std::size_t next_ = 0;
  ManifestWriter& manifest_;
  ManifestWriter& claims_;
  SequenceProgress& progress_;
  std::vector<std::string> hosts_;
};

// With --resume: the frames a claim log shows handed out whose manifest line
// or file did not check out (in flight when the last run ended), named.
void report_unfinished_claims(const fs::path& claim_log, const std::vector<int>& todo) {
  std::ifstream in(claim_log);
  std::map<int, std::string> claimed; // frame -> "rank R on HOST", the last claim
  for (std::string line; std::getline(in, line);) {
    const json j = json::parse(line, nullptr, /*allow_exceptions=*/false);
    if (j.is_object() && j.contains("frame") && j.contains("rank"))
      claimed[j["frame"].get<int>()] =
          "rank " + std::to_string(j["rank"].get<int>()) + " on " + j.value("host", std::string("?"));
  }
  std::string list;
  int count = 0;
  for (int f : todo)
    if (const auto it = claimed.find(f); it != claimed.end() && count++ < 8)
      list += (list.empty() ? "" : ", ") + std::to_string(f) + " (" + it->second + ")";
  if (count)
    std::cerr << "clraster: resume: " << count << " frames handed out before were not finished: " << list
              << (count > 8 ? ", ..." : "") << "; rendering them again\n";
}

void run_rank_zero(const MpiSession& mpi, const Scene& scene, const RenderOptions& render, const std::string& pattern,
                   const SequenceOptions& options) {
  const std::vector<std::string> hosts = mpi.hosts_at_rank_zero();
  const SequencePlan plan = plan_sequence(scene, pattern, options);
  const fs::path claim_log = plan.manifest.parent_path() / claim_log_name(options.shard);
  if (options.resume)
    report_unfinished_claims(claim_log, plan.todo);
  ManifestWriter manifest(plan.manifest, !options.resume);
  ManifestWriter claims(claim_log, !options.resume);
  SequenceProgress progress(plan.frames.size());
  progress.skipped(plan.frames.size() - plan.todo.size());
  FrameDispatcher dispatcher(plan.todo, manifest, claims, progress, hosts);
  std::jthread server([&](std::stop_token stop) {
    try {
      dispatcher.serve(mpi.size() - 1, stop);
    } catch (const std::exception& e) { // a full disk under the manifest, say: the job cannot go on
      abort_job(0, e.what());
    }
  });
  SequenceRenderer renderer(scene, render, pattern);
  while (const std::optional<int> frame = dispatcher.claim(0))
    dispatcher.finished(renderer.render_frame(*frame));
  server.join(); // the others' last frames; leaving early (an exception) stops it
}

// A rank other than 0: asks for a frame, renders it, sends its manifest line
// with the next request. The first request goes out before the renderer
// exists, so rank 0 has it waiting when it starts handing out frames and the
// OpenCL start-up overlaps rank 0's planning.
void run_worker(const MpiSession& mpi, const Scene& scene, const RenderOptions& render, const std::string& pattern) {
  mpi.hosts_at_rank_zero();
  std::optional<SequenceRenderer> renderer;
  std::string finished; // the last frame's manifest line
  for (;;) {
    MPI_Send(finished.data(), int(finished.size()), MPI_CHAR, 0, kTagReady, MPI_COMM_WORLD);
    int frame = kNoMoreFrames;
    MPI_Request request;
    MPI_Irecv(&frame, 1, MPI_INT, 0, kTagFrame, MPI_COMM_WORLD, &request);
    wait_polling(request);
    if (frame == kNoMoreFrames)
      return;
    if (!renderer)
      renderer.emplace(scene, render, pattern);
    finished = renderer->render_frame(frame).line();
  }
}

} // namespace

bool run_sequence_mpi(const Scene& scene, const RenderOptions& render, const std::string& pattern,
                      const SequenceOptions& options, int threads) {
  MpiSession mpi;
  try {
    place_workers(mpi, threads);
    if (mpi.rank() == 0)
      run_rank_zero(mpi, scene, render, pattern, options);
    else
      run_worker(mpi, scene, render, pattern);
  } catch (const std::exception& e) {
    abort_job(mpi.rank(), e.what());
  }
  return mpi.rank() == 0;
}

#endif

} // namespace clr::sequence
