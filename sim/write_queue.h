#pragma once
// sim::WriteQueue runs a loop's file work (image and PCD encoding, atomic writes) on one background
// thread, so that the loop's thread goes on to the next frame. Jobs run in the order they were
// pushed; at most `depth` wait, and Push blocks while that many do (memory stays bounded when the
// disk is slower than the loop). A job that throws stops the queue: the next Push or Wait rethrows
// its error and drops the jobs after it, so nothing is written after a failure.

#include <condition_variable>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>

namespace seeksim::sim {

class WriteQueue {
 public:
  explicit WriteQueue(int depth = 2);
  // Waits for the queued jobs (their errors are dropped: call Wait to see them).
  ~WriteQueue();
  WriteQueue(const WriteQueue&) = delete;
  WriteQueue& operator=(const WriteQueue&) = delete;

  // Queues `job`; rethrows an earlier job's error instead.
  void Push(std::function<void()> job);
  // Returns when every queued job has run; rethrows the first error.
  void Wait();

 private:
  void Run();
  void RethrowLocked(std::unique_lock<std::mutex>& lock);

  const int depth_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::function<void()>> jobs_;
  bool running_ = false, stop_ = false;
  std::exception_ptr error_;
  std::thread thread_;
};

}  // namespace seeksim::sim
