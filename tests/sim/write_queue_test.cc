#include "sim/write_queue.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

#include "sim/check.h"

namespace seeksim::sim {
namespace {

TEST(WriteQueueTest, JobsRunInTheOrderPushedOffTheCallersThread) {
  std::vector<int> order;
  std::thread::id ran_on;
  {
    WriteQueue queue(2);
    for (int i = 0; i < 50; ++i) {
      queue.Push([&order, &ran_on, i] {
        order.push_back(i);
        ran_on = std::this_thread::get_id();
      });
    }
    queue.Wait();
    ASSERT_EQ(order.size(), 50u);
  }
  for (int i = 0; i < 50; ++i) EXPECT_EQ(order[i], i);
  EXPECT_NE(ran_on, std::this_thread::get_id());
}

// Push blocks while `depth` jobs wait: a loop faster than its disk holds at most depth + 1 frames.
TEST(WriteQueueTest, PushWaitsWhileTheQueueIsFull) {
  std::atomic<bool> release{false};
  std::atomic<int> pushed{0};
  WriteQueue queue(1);
  std::thread producer([&] {
    for (int i = 0; i < 4; ++i) {
      queue.Push([&] {
        while (!release) std::this_thread::sleep_for(std::chrono::milliseconds(1));
      });
      ++pushed;
    }
  });
  // One job runs (and blocks), one waits; the third Push blocks, and stays blocked.
  for (int i = 0; i < 500 && pushed < 2; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  EXPECT_EQ(pushed.load(), 2);
  release = true;
  producer.join();
  queue.Wait();
  EXPECT_EQ(pushed.load(), 4);
}

// A failed write stops the queue: its error comes back from the next Push or Wait, and the jobs
// queued after it never run.
TEST(WriteQueueTest, AFailedJobsErrorIsRethrownAndLaterJobsAreDropped) {
  std::atomic<int> ran{0};
  std::atomic<bool> release{false};
  WriteQueue queue(8);
  queue.Push([&] {
    while (!release) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    throw Error("disk full writing frame 3");
  });
  queue.Push([&] { ++ran; });
  queue.Push([&] { ++ran; });
  release = true;
  try {
    queue.Wait();
    FAIL() << "Wait returned after a failed job";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "disk full writing frame 3");
  }
  EXPECT_EQ(ran.load(), 0);
  // The queue goes on after its error was seen.
  queue.Push([&] { ++ran; });
  queue.Wait();
  EXPECT_EQ(ran.load(), 1);
}

TEST(WriteQueueTest, ADepthBelowOneIsRefused) { EXPECT_THROW(WriteQueue(0), Error); }

}  // namespace
}  // namespace seeksim::sim
