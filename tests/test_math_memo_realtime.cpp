// The expressions' math memo on a fresh thread allocates nothing (src/plant/math_memo.hpp): in this
// executable (the library linked in), and in a dlopened shared object (as in the Python module),
// where thread-local storage of the default model is reached through __tls_get_addr, which
// allocates a thread's block at its first access. The control (the same memo built with the
// default TLS model) shows that the counter sees that allocation.
#include <dlfcn.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <string>
#include <thread>

#include "mrm/plant/expression.hpp"
#include "realtime_counter.hpp"

namespace rt = mrm::test_support::rt;

namespace {

std::string beside_this_executable(const std::string& name) {
  char buf[4096];
  const ssize_t n = ::readlink("/proc/self/exe", buf, sizeof buf - 1);
  std::string exe(buf, n > 0 ? static_cast<std::size_t>(n) : 0);
  return exe.substr(0, exe.rfind('/') + 1) + name;
}

// The counts of `f` run on a new thread, counting from its first instruction.
template <class F>
rt::Counts on_a_fresh_thread(F f) {
  rt::Counts counts;
  std::thread th([&] {
    rt::start();
    f();
    counts = rt::stop();
  });
  th.join();
  return counts;
}

// The math memo built into a shared object beside this executable (tests/CMakeLists.txt), loaded now.
class MemoLibrary {
 public:
  explicit MemoLibrary(const std::string& name) : handle_(::dlopen(beside_this_executable(name).c_str(), RTLD_NOW)) {
    if (handle_ == nullptr) return;
    sin_ = reinterpret_cast<double (*)(double)>(::dlsym(handle_, "mrm_test_math_memo_sin"));
  }
  ~MemoLibrary() {
    if (handle_ != nullptr) ::dlclose(handle_);
  }
  MemoLibrary(const MemoLibrary&) = delete;
  MemoLibrary& operator=(const MemoLibrary&) = delete;
  double (*sin() const)(double) { return sin_; }

 private:
  void* handle_;
  double (*sin_)(double) = nullptr;
};

}  // namespace

TEST(MathMemoRealTime, FirstEvaluationOnAFreshThreadAllocatesNothing) {
  const mrm::SourceLocation where{"test", 0, "expr"};
  mrm::Expression e("0.3*sin(t) - 0.2*cos(t)^2 + exp(-t) + tanh(t) + log(t)", std::vector<std::string>{"t"}, where);
  e.set(0, 0.37);
  double v = 0.0;
  const rt::Counts counts = on_a_fresh_thread([&] { v = e.eval(); });
  EXPECT_TRUE(counts.none()) << counts;
  EXPECT_TRUE(std::isfinite(v));
}

TEST(MathMemoRealTime, FirstLookupOnAFreshThreadInADlopenedLibraryAllocatesNothing) {
  const MemoLibrary lib("test_math_memo_module_initial_exec.so");
  ASSERT_NE(lib.sin(), nullptr) << ::dlerror();
  double v = 0.0;
  const rt::Counts counts = on_a_fresh_thread([&] { v = lib.sin()(0.37); });
  EXPECT_TRUE(counts.none()) << counts;
  EXPECT_EQ(v, std::sin(0.37));
}

TEST(MathMemoRealTime, ControlTheDefaultTlsModelAllocatesOnAFreshThread) {
  // Not a property of the memo: evidence that the test above would see __tls_get_addr's
  // allocation, were the memo's table of the default TLS model.
  const MemoLibrary lib("test_math_memo_module_global_dynamic.so");
  ASSERT_NE(lib.sin(), nullptr) << ::dlerror();
  const rt::Counts counts = on_a_fresh_thread([&] { (void)lib.sin()(0.37); });
  EXPECT_GT(counts.allocations, 0);
}
