#pragma once
// A deliberate violation of the real-time contract, compiled in only by the test build
// `cmake -DMRM_TEST_INJECT_ALLOC=ON` (scripts/check_realtime_tests.sh): a heap-allocating
// Eigen::VectorXd at the start of plant_step(), of every controller's update(), of the C
// interface's init, reset and update (joint_controller_c.cpp) and at a miss of the expressions'
// math memo (plant/math_memo.cpp). It shows that the real-time tests (tests/test_realtime_alloc.cpp,
// tests/test_ctl_alloc.cpp, tests/test_math_memo_realtime.cpp) turn red when such code is added. In
// every other build the macro is empty.
#ifdef MRM_TEST_INJECT_ALLOC
#include <Eigen/Core>
#define MRM_REALTIME_VIOLATION_FOR_TESTS()                           \
  do {                                                               \
    Eigen::VectorXd injected_violation_(8);                          \
    asm volatile("" : : "r"(injected_violation_.data()) : "memory"); \
  } while (false)
#else
#define MRM_REALTIME_VIOLATION_FOR_TESTS() \
  do {                                     \
  } while (false)
#endif
