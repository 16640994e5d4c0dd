// The real-time counter (realtime_counter.hpp) sees each way of breaking the contract on
// purpose, one at a time, and nothing when nothing happens: a counter that cannot see a
// violation would make the real-time tests green for the wrong reason.
#include <gtest/gtest.h>

#include <fmt/core.h>
#include <Eigen/Core>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <mutex>
#include <new>
#include <shared_mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "realtime_counter.hpp"

namespace rt = mrm::test_support::rt;

namespace {
// Keeps the compiler from removing an allocation it could prove unused.
void escape(const void* p) { asm volatile("" : : "r"(p) : "memory"); }
volatile int g_size = 7;  // sizes the optimiser cannot see

template <class F>
rt::Counts counts_of(F&& f) {
  rt::start();
  f();
  return rt::stop();
}
}  // namespace

TEST(RealtimeCounter, SeesNothingWhenNothingHappens) {
  Eigen::VectorXd v(g_size);
  const rt::Counts c = counts_of([&] {
    v.setConstant(1.0);
    v *= 2.0;
    escape(v.data());
  });
  EXPECT_TRUE(c.none()) << c;
}

TEST(RealtimeCounter, SeesEveryKindOfAllocation) {
  const int n = g_size;
  auto allocations = [](auto&& f) { return counts_of(f).allocations; };
  EXPECT_GE(allocations([&] {
              Eigen::VectorXd v(n);  // Eigen's aligned malloc
              escape(v.data());
            }),
            1)
      << "Eigen::VectorXd";
  EXPECT_GE(allocations([&] {
              Eigen::MatrixXd m = Eigen::MatrixXd::Identity(n, n) * 2.0;  // an expression's temporary
              escape(m.data());
            }),
            1)
      << "Eigen::MatrixXd expression";
  EXPECT_GE(allocations([&] {
              void* p = std::malloc(static_cast<std::size_t>(n));
              escape(p);
              std::free(p);
            }),
            1)
      << "malloc";
  EXPECT_GE(allocations([&] {
              void* p = std::calloc(static_cast<std::size_t>(n), 8);
              escape(p);
              p = std::realloc(p, 1000);
              escape(p);
              std::free(p);
            }),
            2)
      << "calloc + realloc";
  EXPECT_GE(allocations([&] {
              void* p = std::aligned_alloc(64, 64 * static_cast<std::size_t>(n));
              escape(p);
              std::free(p);
              void* q = nullptr;
              ASSERT_EQ(posix_memalign(&q, 64, 64), 0);
              escape(q);
              std::free(q);
            }),
            2)
      << "aligned_alloc + posix_memalign";
  EXPECT_GE(allocations([&] {
              auto* p = new double(1.0);
              escape(p);
              delete p;
            }),
            1)
      << "operator new";
  EXPECT_GE(allocations([&] {
              auto* p = new double[static_cast<std::size_t>(n)];
              escape(p);
              delete[] p;
            }),
            1)
      << "operator new[]";
  struct alignas(128) Wide {
    double x[16];
  };
  EXPECT_GE(allocations([&] {
              auto* p = new Wide;
              escape(p);
              delete p;
            }),
            1)
      << "aligned operator new";
  EXPECT_GE(allocations([&] {
              std::vector<double> v(static_cast<std::size_t>(n));
              std::string s(100, 'x');
              escape(v.data());
              escape(s.data());
            }),
            2)
      << "std::vector + std::string";
  EXPECT_GE(allocations([&] {
              auto p = std::make_shared<int>(n);
              escape(p.get());
            }),
            1)
      << "std::make_shared";
}

TEST(RealtimeCounter, SeesLocks) {
  std::mutex m;
  std::shared_mutex sm;
  EXPECT_GE(counts_of([&] { std::lock_guard<std::mutex> lock(m); }).locks, 1) << "std::mutex";
  EXPECT_GE(counts_of([&] {
              if (m.try_lock()) m.unlock();
            }).locks,
            1)
      << "try_lock";
  EXPECT_GE(counts_of([&] { std::shared_lock<std::shared_mutex> lock(sm); }).locks, 1) << "shared lock";
  EXPECT_GE(counts_of([&] { std::unique_lock<std::shared_mutex> lock(sm); }).locks, 1) << "exclusive lock";
}

TEST(RealtimeCounter, SeesEveryWayOfPrinting) {
  EXPECT_GE(counts_of([] { std::printf("x"); }).writes, 1) << "printf (buffered)";
  EXPECT_GE(counts_of([] { std::fputs("x", stderr); }).writes, 1) << "fputs to stderr";
  EXPECT_GE(counts_of([] { std::cout << 'x'; }).writes, 1) << "std::cout";
  EXPECT_GE(counts_of([] { std::cerr << 'x'; }).writes, 1) << "std::cerr";
  EXPECT_GE(counts_of([] { fmt::print("x"); }).writes, 1) << "fmt::print";
  EXPECT_GE(counts_of([] { (void)!::write(1, "x", 1); }).writes, 1) << "write(2) to stdout";
  std::FILE* f = std::tmpfile();
  const int fd = ::fileno(f);
  EXPECT_GE(counts_of([&] { (void)!::write(fd, "x", 1); }).writes, 1) << "write(2) to a file";
  std::fclose(f);
}

TEST(RealtimeCounter, SeesThrows) {
  EXPECT_EQ(counts_of([] {
              try {
                throw std::runtime_error("caught on the spot");
              } catch (const std::exception& e) {
                escape(&e);
              }
            }).throws,
            1)
      << "throw in this file";
  EXPECT_GE(counts_of([] {
              try {
                std::vector<int> v;
                (void)v.at(static_cast<std::size_t>(g_size));  // thrown inside libstdc++
              } catch (const std::out_of_range&) {
              }
            }).throws,
            1)
      << "std::vector::at";
}
