#include "mrm/core/parallel_for.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

namespace mrm {

int default_workers() noexcept { return static_cast<int>(std::max(1u, std::thread::hardware_concurrency())); }

void parallel_for(int workers, const std::function<long()>& next, const std::function<void(long)>& body) {
  if (workers > kMaxWorkers)
    throw std::invalid_argument("workers: at most " + std::to_string(kMaxWorkers) + " threads; got " +
                                std::to_string(workers));
  const int n = workers > 0 ? workers : std::min(default_workers(), kMaxWorkers);
  std::atomic<bool> stop{false};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto fail = [&](std::exception_ptr e) {
    std::lock_guard<std::mutex> lock(error_mutex);
    if (!error) error = std::move(e);
    stop = true;
  };
  auto work = [&] {
    try {
      for (long i = next(); i >= 0 && !stop.load(); i = next()) body(i);
    } catch (...) {
      fail(std::current_exception());
    }
  };
  std::vector<std::thread> threads;
  threads.reserve(static_cast<std::size_t>(n - 1));
  for (int w = 1; w < n; ++w) {
    // Any failure to start one (std::system_error from pthread_create, std::bad_alloc for its
    // state) stops the pool: nothing may leave this loop with started threads unjoined.
    std::string why;
    try {
      threads.emplace_back(work);
      continue;
    } catch (const std::exception& e) {
      why = e.what();
    } catch (...) {
      why = "unknown error";
    }
    fail(std::make_exception_ptr(std::runtime_error("could not start worker thread " + std::to_string(w + 1) + " of " +
                                                    std::to_string(n) + " (" + why + "); the " + std::to_string(w) +
                                                    " started were stopped and joined: ask for fewer workers")));
    break;
  }
  work();  // the calling thread is one of the workers
  for (auto& t : threads) t.join();
  if (error) std::rethrow_exception(error);
}

void parallel_for_each(int workers, long count, const std::function<void(long)>& body) {
  if (workers > kMaxWorkers)
    throw std::invalid_argument("workers: at most " + std::to_string(kMaxWorkers) + " threads; got " +
                                std::to_string(workers));
  if (count <= 0) return;
  std::atomic<long> next{0};
  const int n = workers > 0 ? workers : default_workers();
  parallel_for(
      static_cast<int>(std::min<long>(n, count)),
      [&] {
        const long i = next++;
        return i < count ? i : -1;
      },
      body);
}

}  // namespace mrm
