// The one thread pool (mrm/core/parallel_for.hpp): every index once, the first exception
// rethrown, and a thread that cannot be started reported as an error after the started ones are
// joined (it used to end the process: std::terminate from an unjoined std::thread).
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "mrm/core/parallel_for.hpp"

using namespace mrm;

TEST(ParallelFor, EveryIndexRunsOnce) {
  for (int workers : {0, 1, 2, 7}) {
    std::vector<std::atomic<int>> seen(1000);
    parallel_for_each(workers, 1000, [&](long i) { ++seen[static_cast<std::size_t>(i)]; });
    for (std::size_t i = 0; i < seen.size(); ++i) ASSERT_EQ(seen[i].load(), 1) << workers << " " << i;
  }
  EXPECT_GE(default_workers(), 1);
}

TEST(ParallelFor, TheFirstExceptionIsRethrown) {
  EXPECT_THROW(parallel_for_each(2, 100,
                                 [](long i) {
                                   if (i == 17) throw std::invalid_argument("seventeen");
                                 }),
               std::invalid_argument);
}

// In a child whose address space is too small for the threads' stacks: parallel_for must throw
// (and the child exit normally), not abort.
TEST(ParallelFor, AThreadThatCannotStartIsAnErrorNotAnAbort) {
#ifdef MRM_SANITIZED_BUILD
  GTEST_SKIP() << "a sanitizer's runtime needs more address space than the limit this test sets";
#endif
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    const rlimit limit{256UL << 20, 256UL << 20};  // 256 MB: a few dozen 8 MB stacks
    if (setrlimit(RLIMIT_AS, &limit) != 0) _exit(10);
    try {
      std::atomic<long> ran{0};
      parallel_for_each(kMaxWorkers, 100000, [&](long) { ++ran; });
      _exit(11);  // every thread started: the limit did not bite
    } catch (const std::runtime_error& e) {
      _exit(std::strstr(e.what(), "could not start worker thread") ? 0 : 12);
    } catch (...) {
      _exit(13);
    }
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status)) << "the child was killed by signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), 0);
}

// More workers than the documented limit is an error, never clamped (issue 18, class 3).
TEST(ParallelFor, MoreWorkersThanTheLimitIsAnError) {
  EXPECT_THROW(parallel_for_each(kMaxWorkers + 1, 10, [](long) {}), std::invalid_argument);
  std::atomic<long> ran{0};
  parallel_for_each(kMaxWorkers, 10, [&](long) { ++ran; });
  EXPECT_EQ(ran.load(), 10);
}
