#pragma once
// The one thread pool: runs a body over indices handed out by a thread-safe counter.
#include <functional>

namespace mrm {

// `workers` threads (0: the hardware threads; the calling thread is one of them) run body(i) for
// each i from next() (a thread-safe counter; < 0: none left). The first exception stops the
// others from taking more and is rethrown.
void parallel_for(int workers, const std::function<long()>& next, const std::function<void(long)>& body);

}  // namespace mrm
