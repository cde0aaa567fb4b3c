#include "util/worker_pool.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>

namespace spp::util {
namespace {

TEST(WorkerPool, RunsEveryTaskAndWaits) {
  WorkerPool pool(3);
  std::atomic<int> sum{0};
  parallelFor(pool, 1000, [&](std::size_t i) { sum += static_cast<int>(i); });
  EXPECT_EQ(sum.load(), 999 * 1000 / 2);
}

TEST(WorkerPool, ATasksFailureIsRethrownOnTheCallersThread) {
  // One thread, so that nothing runs between task 7's throw and its failure
  // being recorded (with two, the other thread may run every later task
  // while the first throw unwinds): exactly tasks 0-7 run.
  WorkerPool pool(1);
  const auto caller = std::this_thread::get_id();
  std::atomic<int> ran{0};
  try {
    parallelFor(pool, 100, [&](std::size_t i) {
      ++ran;
      if (i == 7) throw std::runtime_error("point 7");
    });
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "point 7");
    EXPECT_EQ(std::this_thread::get_id(), caller);
  }
  EXPECT_EQ(ran.load(), 8) << "the queued tasks after a failure are dropped";
  EXPECT_THROW(pool.submit([] {}), std::runtime_error) << "the pool keeps its failure";
}

TEST(WorkerPool, AFailureOnEitherOfTwoThreadsReachesTheCaller) {
  WorkerPool pool(2);
  const auto caller = std::this_thread::get_id();
  try {
    parallelFor(pool, 100, [&](std::size_t i) {
      if (i == 7) throw std::runtime_error("point 7");
    });
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "point 7");
    EXPECT_EQ(std::this_thread::get_id(), caller);
  }
}

TEST(WorkerPool, AnyExceptionTypeCrossesThreads) {
  WorkerPool pool(2);
  struct Custom {};
  EXPECT_THROW(parallelFor(pool, 4, [](std::size_t) { throw Custom{}; }), Custom);
}

TEST(WorkerPool, TheQueueIsBounded) {
  WorkerPool pool(1, 2);
  std::atomic<bool> release{false};
  std::atomic<int> submitted{0};
  std::thread producer([&] {
    for (int i = 0; i < 10; ++i) {
      pool.submit([&] {
        while (!release) std::this_thread::sleep_for(std::chrono::milliseconds(1));
      });
      ++submitted;
    }
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  // One task runs, two wait: the fourth submit blocks.
  EXPECT_LE(submitted.load(), 3);
  release = true;
  producer.join();
  pool.wait();
  EXPECT_EQ(submitted.load(), 10);
}

TEST(WorkerPool, DestroyedWithWorkQueuedItJoinsEveryThread) {
  std::atomic<int> ran{0};
  {
    WorkerPool pool(2, 100);
    for (int i = 0; i < 50; ++i) {
      pool.submit([&] {
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
        ++ran;
      });
    }
  }  // no wait(): queued tasks are dropped, running ones finish
  const int after = ran.load();
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_EQ(ran.load(), after) << "no thread runs on after the pool";
}

}  // namespace
}  // namespace spp::util
