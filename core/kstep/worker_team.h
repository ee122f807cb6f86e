// The threads of one map build. The calling thread is worker 0 and works too; Run() hands
// out the chunks of a stage in order, each to whichever worker is free, and returns when all
// are done (a helper that wakes after every chunk is taken skips the stage). A stage whose
// chunks write disjoint data, each depending only on its chunk, gives the same bytes for any
// team size.
#ifndef FOOTHOLD_CORE_KSTEP_WORKER_TEAM_H_
#define FOOTHOLD_CORE_KSTEP_WORKER_TEAM_H_

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace foothold::kstep {

class WorkerTeam {
 public:
  // threads >= 1 (clamped); threads - 1 are started here and joined by the destructor.
  explicit WorkerTeam(int threads);
  ~WorkerTeam();
  WorkerTeam(const WorkerTeam&) = delete;
  WorkerTeam& operator=(const WorkerTeam&) = delete;

  int size() const { return static_cast<int>(threads_.size()) + 1; }

  // task(chunk, worker) for every chunk in [0, num_chunks), worker in [0, size()); worker 0 is
  // the caller. An exception thrown by a task is rethrown here once every worker has stopped.
  void Run(int64_t num_chunks, const std::function<void(int64_t chunk, int worker)>& task);

  // Threads for a build: `requested` (0 or less: one per hardware thread; at most
  // kMaxThreads), fewer when the work is too small to pay for waking them (`work` items, each
  // worth about a segment test).
  static int ThreadsFor(int requested, int64_t work);
  static constexpr int kMaxThreads = 256;

 private:
  void Work(int worker);
  void Drain(int worker);

  std::vector<std::thread> threads_;
  std::mutex mu_;
  std::condition_variable wake_;
  std::condition_variable idle_;
  const std::function<void(int64_t, int)>* task_ = nullptr;
  int64_t num_chunks_ = 0;
  std::atomic<int64_t> next_chunk_{0};
  uint64_t generation_ = 0;
  bool open_ = false;  // helpers may still join the current stage
  int active_ = 0;     // helpers inside the current stage
  bool stop_ = false;
  std::exception_ptr error_;
};

}  // namespace foothold::kstep

#endif  // FOOTHOLD_CORE_KSTEP_WORKER_TEAM_H_
