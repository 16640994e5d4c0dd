#include "mrm/core/parallel_for.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace mrm {

void parallel_for(int workers, const std::function<long()>& next, const std::function<void(long)>& body) {
  const int n = workers > 0 ? workers : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::atomic<bool> stop{false};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto work = [&] {
    try {
      for (long i = next(); i >= 0 && !stop.load(); i = next()) body(i);
    } catch (...) {
      std::lock_guard<std::mutex> lock(error_mutex);
      if (!error) error = std::current_exception();
      stop = true;
    }
  };
  std::vector<std::thread> threads;
  for (int w = 1; w < n; ++w) threads.emplace_back(work);
  work();  // the calling thread is one of the workers
  for (auto& t : threads) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace mrm
