#pragma once
// Counts what the real-time code (plant step, controller reset/update) must never do, at the
// level of the C library, so that every path is seen:
//   allocations: malloc, calloc, realloc, reallocarray, free is not counted, memalign,
//     aligned_alloc, posix_memalign, valloc, pvalloc. Everything that allocates ends here:
//     Eigen's dynamic matrices (std::malloc / its aligned_malloc), operator new and new[] (also
//     the aligned ones; libstdc++'s operator new calls malloc), std::string, std::vector.
//     Defined in the test executable, these interpose glibc's (which exports the originals as
//     __libc_malloc etc.); the library under test is linked statically into the executable.
//   locks: pthread_mutex_lock, pthread_mutex_trylock, pthread_rwlock_rdlock and _wrlock
//     (std::mutex, std::shared_mutex, std::condition_variable's relock all call these).
//   writes: write(2) and writev(2) called directly, and any byte that reaches stdout or stderr
//     by any path (stdio, iostream, fmt, a direct write): both descriptors point at scratch files
//     while the region is open, and their sizes are compared after a flush.
//   throws: __cxa_throw (every C++ throw expression, also one caught on the spot).
// Not seen: glibc-internal calls (e.g. printf's own write, which is why stdout/stderr are
// checked by size), syscalls made without the C library, spinlocks on std::atomic.
//
// Include in exactly ONE .cpp of a test executable (it defines the C functions).
#include <dlfcn.h>
#include <errno.h>
#include <pthread.h>
#include <sys/uio.h>
#include <unistd.h>

#include <atomic>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <ostream>
#include <typeinfo>

extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void __libc_free(void*);
void* __libc_memalign(std::size_t, std::size_t);
void* __libc_valloc(std::size_t);
void* __libc_pvalloc(std::size_t);
}

namespace mrm::test_support::rt {

struct Counts {
  long allocations = 0;
  long locks = 0;
  long writes = 0;  // direct write/writev calls plus bytes that reached stdout/stderr
  long throws = 0;
  bool none() const { return allocations == 0 && locks == 0 && writes == 0 && throws == 0; }
};

namespace detail {
inline std::atomic<bool> on{false};
inline std::atomic<long> allocations{0}, locks{0}, writes{0}, throws{0};
inline void count(std::atomic<long>& c) {
  if (on.load(std::memory_order_relaxed)) c.fetch_add(1, std::memory_order_relaxed);
}

// The real functions behind the ones defined below, looked up before main().
struct Next {
  int (*mutex_lock)(pthread_mutex_t*);
  int (*mutex_trylock)(pthread_mutex_t*);
  int (*rwlock_rdlock)(pthread_rwlock_t*);
  int (*rwlock_wrlock)(pthread_rwlock_t*);
  ssize_t (*write)(int, const void*, std::size_t);
  ssize_t (*writev)(int, const struct iovec*, int);
  void (*cxa_throw)(void*, void*, void (*)(void*));
  template <class F>
  static F find(const char* name) {
    void* p = ::dlsym(RTLD_NEXT, name);
    if (p == nullptr) {
      std::fprintf(stderr, "realtime_counter.hpp: dlsym(%s) failed\n", name);
      std::abort();
    }
    return reinterpret_cast<F>(p);
  }
  Next()
      : mutex_lock(find<decltype(mutex_lock)>("pthread_mutex_lock")),
        mutex_trylock(find<decltype(mutex_trylock)>("pthread_mutex_trylock")),
        rwlock_rdlock(find<decltype(rwlock_rdlock)>("pthread_rwlock_rdlock")),
        rwlock_wrlock(find<decltype(rwlock_wrlock)>("pthread_rwlock_wrlock")),
        write(find<decltype(write)>("write")),
        writev(find<decltype(writev)>("writev")),
        cxa_throw(find<decltype(cxa_throw)>("__cxa_throw")) {}
};
inline Next& next() {
  static Next n;  // first use is before main() (static initialisation of some library), never in a region
  return n;
}
inline const bool looked_up = (next(), true);

// stdout and stderr are pointed at scratch files while a region is open.
struct Redirect {
  int saved[2] = {-1, -1};
  int scratch[2] = {-1, -1};
};
inline Redirect redirect;
inline long scratch_bytes() {
  long n = 0;
  for (int fd : redirect.scratch)
    if (fd >= 0) n += static_cast<long>(::lseek(fd, 0, SEEK_END));
  return n;
}
}  // namespace detail

// Opens a counted region (one at a time; counts every thread of the process).
inline void start() {
  std::fflush(nullptr);
  for (int i = 0; i < 2; ++i) {
    std::FILE* f = std::tmpfile();
    detail::redirect.scratch[i] = ::dup(::fileno(f));
    std::fclose(f);
    detail::redirect.saved[i] = ::dup(i + 1);
    ::dup2(detail::redirect.scratch[i], i + 1);
  }
  detail::allocations = detail::locks = detail::writes = detail::throws = 0;
  detail::on = true;
}

// Closes the region and returns what happened in it.
inline Counts stop() {
  std::fflush(nullptr);  // text buffered in the region reaches the scratch files
  detail::on = false;
  Counts c{detail::allocations.load(), detail::locks.load(), detail::writes.load() + detail::scratch_bytes(),
           detail::throws.load()};
  for (int i = 0; i < 2; ++i) {
    ::dup2(detail::redirect.saved[i], i + 1);
    ::close(detail::redirect.saved[i]);
    ::close(detail::redirect.scratch[i]);
    detail::redirect.saved[i] = detail::redirect.scratch[i] = -1;
  }
  return c;
}

inline std::ostream& operator<<(std::ostream& o, const Counts& c) {
  return o << c.allocations << " allocations, " << c.locks << " locks, " << c.writes << " writes, " << c.throws
           << " throws";
}

}  // namespace mrm::test_support::rt

// ---- the interposed C functions ----
namespace rt_detail = mrm::test_support::rt::detail;

extern "C" {
void* malloc(std::size_t n) noexcept {
  rt_detail::count(rt_detail::allocations);
  return __libc_malloc(n);
}
void* calloc(std::size_t k, std::size_t n) noexcept {
  rt_detail::count(rt_detail::allocations);
  return __libc_calloc(k, n);
}
void* realloc(void* p, std::size_t n) noexcept {
  rt_detail::count(rt_detail::allocations);
  return __libc_realloc(p, n);
}
void* reallocarray(void* p, std::size_t k, std::size_t n) noexcept {
  if (n != 0 && k > static_cast<std::size_t>(-1) / n) {
    errno = ENOMEM;
    return nullptr;
  }
  return realloc(p, k * n);
}
void free(void* p) noexcept { __libc_free(p); }
void* memalign(std::size_t a, std::size_t n) noexcept {
  rt_detail::count(rt_detail::allocations);
  return __libc_memalign(a, n);
}
void* aligned_alloc(std::size_t a, std::size_t n) noexcept { return memalign(a, n); }
int posix_memalign(void** out, std::size_t a, std::size_t n) noexcept {
  if (a % sizeof(void*) != 0 || (a & (a - 1)) != 0) return EINVAL;
  void* p = memalign(a, n);
  if (p == nullptr) return ENOMEM;
  *out = p;
  return 0;
}
void* valloc(std::size_t n) noexcept {
  rt_detail::count(rt_detail::allocations);
  return __libc_valloc(n);
}
void* pvalloc(std::size_t n) noexcept {
  rt_detail::count(rt_detail::allocations);
  return __libc_pvalloc(n);
}

int pthread_mutex_lock(pthread_mutex_t* m) noexcept {
  rt_detail::count(rt_detail::locks);
  return rt_detail::next().mutex_lock(m);
}
int pthread_mutex_trylock(pthread_mutex_t* m) noexcept {
  rt_detail::count(rt_detail::locks);
  return rt_detail::next().mutex_trylock(m);
}
int pthread_rwlock_rdlock(pthread_rwlock_t* l) noexcept {
  rt_detail::count(rt_detail::locks);
  return rt_detail::next().rwlock_rdlock(l);
}
int pthread_rwlock_wrlock(pthread_rwlock_t* l) noexcept {
  rt_detail::count(rt_detail::locks);
  return rt_detail::next().rwlock_wrlock(l);
}

ssize_t write(int fd, const void* buf, std::size_t n) {
  rt_detail::count(rt_detail::writes);
  return rt_detail::next().write(fd, buf, n);
}
ssize_t writev(int fd, const struct iovec* iov, int count) {
  rt_detail::count(rt_detail::writes);
  return rt_detail::next().writev(fd, iov, count);
}

// The signature GCC declares for itself (the type is a std::type_info*).
[[noreturn]] void __cxa_throw(void* exception, void* type, void (*destroy)(void*)) {
  rt_detail::count(rt_detail::throws);
  rt_detail::next().cxa_throw(exception, type, destroy);
  std::abort();  // not reached
}
}
