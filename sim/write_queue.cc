#include "sim/write_queue.h"

#include "sim/check.h"

namespace seeksim::sim {

WriteQueue::WriteQueue(int depth) : depth_(depth) {
  SEEKSIM_THROW_UNLESS(depth >= 1, "WriteQueue: depth " << depth << " must be >= 1");
  thread_ = std::thread([this] { Run(); });
}

WriteQueue::~WriteQueue() {
  {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [&] { return (jobs_.empty() && !running_) || error_; });
    stop_ = true;
  }
  changed_.notify_all();
  thread_.join();
}

void WriteQueue::Run() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    changed_.wait(lock, [&] { return stop_ || !jobs_.empty(); });
    if (stop_) return;
    std::function<void()> job = std::move(jobs_.front());
    jobs_.pop_front();
    running_ = true;
    lock.unlock();
    changed_.notify_all();  // a place in the queue is free
    std::exception_ptr failed;
    try {
      job();
    } catch (...) {
      failed = std::current_exception();
    }
    lock.lock();
    running_ = false;
    if (failed && !error_) {
      error_ = failed;
      jobs_.clear();
    }
    changed_.notify_all();
  }
}

void WriteQueue::RethrowLocked(std::unique_lock<std::mutex>&) {
  if (!error_) return;
  std::exception_ptr e = error_;
  error_ = nullptr;
  jobs_.clear();
  std::rethrow_exception(e);
}

void WriteQueue::Push(std::function<void()> job) {
  {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [&] { return static_cast<int>(jobs_.size()) < depth_ || error_; });
    RethrowLocked(lock);
    jobs_.push_back(std::move(job));
  }
  changed_.notify_all();
}

void WriteQueue::Wait() {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return (jobs_.empty() && !running_) || error_; });
  RethrowLocked(lock);
}

}  // namespace seeksim::sim
