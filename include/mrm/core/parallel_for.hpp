#pragma once
// The one thread pool: runs a body over indices handed out by a thread-safe counter. Campaigns,
// tuning, studies and the validation pass all run on it, and "all cores" is decided here once.
#include <functional>

namespace mrm {

// The most workers a pool takes (the CLI's and Python's --workers/workers: 1 .. kMaxWorkers;
// docs/campaigns.md). More than that is std::invalid_argument, never clamped.
inline constexpr int kMaxWorkers = 1024;

// The number of workers "all cores" means: std::thread::hardware_concurrency() (at least 1).
int default_workers() noexcept;

// `workers` threads (0: default_workers(); the calling thread is one of them) run body(i) for
// each i from next() (a thread-safe counter; < 0: none left). The first exception stops the
// others from taking more and is rethrown. A thread that cannot be started (the system's limit
// on threads, memory for its stack) stops the pool the same way: the threads already started
// finish the index they hold and are joined, and std::runtime_error says how many started.
void parallel_for(int workers, const std::function<long()>& next, const std::function<void(long)>& body);

// The same over the indices 0 .. count-1, with at most `count` threads.
void parallel_for_each(int workers, long count, const std::function<void(long)>& body);

}  // namespace mrm
