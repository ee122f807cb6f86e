#include "core/kstep/worker_team.h"

#include <algorithm>

namespace foothold::kstep {
namespace {

// Below this much work per thread, a helper costs more than it saves. A helper is a new
// thread on a core that may be asleep: in footholdd, where every build follows an idle
// spell, the thesis room at ds 0.25 (12 403 pairs) built in about 1.2 ms on one thread
// against 1.45 ms on two (30 builds each, docs/numbers.md), and ds 0.1 (77 815 pairs) in the
// same time either way.
constexpr int64_t kMinWorkPerThread = 1 << 15;

}  // namespace

WorkerTeam::WorkerTeam(int threads) {
  for (int w = 1; w < std::max(1, threads); ++w) threads_.emplace_back([this, w] { Work(w); });
}

WorkerTeam::~WorkerTeam() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    stop_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : threads_) t.join();
}

int WorkerTeam::ThreadsFor(int requested, int64_t work) {
  int threads = std::min(requested, kMaxThreads);
  if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int64_t useful = std::max<int64_t>(1, work / kMinWorkPerThread);
  return static_cast<int>(std::min<int64_t>(threads, useful));
}

void WorkerTeam::Drain(int worker) {
  for (int64_t chunk = next_chunk_.fetch_add(1); chunk < num_chunks_;
       chunk = next_chunk_.fetch_add(1)) {
    try {
      (*task_)(chunk, worker);
    } catch (...) {
      std::lock_guard<std::mutex> lock(mu_);
      if (!error_) error_ = std::current_exception();
      next_chunk_.store(num_chunks_);  // the others stop at their next claim
    }
  }
}

void WorkerTeam::Run(int64_t num_chunks,
                     const std::function<void(int64_t chunk, int worker)>& task) {
  if (num_chunks <= 0) return;
  // A single chunk, or no helpers: the caller does it all, nobody is woken.
  const bool wake = num_chunks > 1 && !threads_.empty();
  {
    std::lock_guard<std::mutex> lock(mu_);
    task_ = &task;
    num_chunks_ = num_chunks;
    next_chunk_.store(0);
    error_ = nullptr;
    open_ = wake;
    if (wake) ++generation_;
  }
  if (wake) wake_.notify_all();
  Drain(0);
  std::unique_lock<std::mutex> lock(mu_);
  // Helpers that have not joined by now skip this stage: on a busy machine one may wake long
  // after the caller has done every chunk, and nobody waits for it. Those that joined may
  // still be in a chunk.
  open_ = false;
  idle_.wait(lock, [this] { return active_ == 0; });
  task_ = nullptr;
  if (error_) std::rethrow_exception(error_);
}

void WorkerTeam::Work(int worker) {
  uint64_t seen = 0;
  for (;;) {
    {
      std::unique_lock<std::mutex> lock(mu_);
      wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
      if (!open_) continue;  // the stage is over already
      ++active_;
    }
    Drain(worker);
    std::lock_guard<std::mutex> lock(mu_);
    if (--active_ == 0) idle_.notify_one();
  }
}

}  // namespace foothold::kstep
