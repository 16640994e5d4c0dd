# Sanitizer and fuzzing builds (scripts/test_sanitizers.sh runs them; docs/fuzzing.md).
#   MRM_SANITIZE=address,undefined  the whole test suite under ASan + UBSan
#   MRM_SANITIZE=thread             only the tests that run threads (MRM_THREADED_TESTS in tests/)
#   MRM_BUILD_FUZZ=ON               the libFuzzer targets in fuzz/ (clang only; implies address,undefined)
# Every finding stops the program (-fno-sanitize-recover=all), so that undefined behaviour fails a
# test instead of printing a line that nobody reads.
option(MRM_BUILD_FUZZ "Build the libFuzzer targets in fuzz/ (needs clang; implies MRM_SANITIZE=address,undefined)" OFF)
set(MRM_SANITIZE "" CACHE STRING "Sanitizers for every target: address,undefined or thread (empty: none)")

if(MRM_BUILD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "MRM_BUILD_FUZZ needs clang (libFuzzer), e.g. CC=clang-14 CXX=clang++-14")
  endif()
  if(MRM_SANITIZE STREQUAL "")
    set(MRM_SANITIZE "address,undefined" CACHE STRING "" FORCE)
  endif()
  if(MRM_SANITIZE MATCHES "thread")
    message(FATAL_ERROR "MRM_BUILD_FUZZ runs under address,undefined, not thread")
  endif()
endif()

if(NOT MRM_SANITIZE STREQUAL "")
  add_compile_options(-fsanitize=${MRM_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${MRM_SANITIZE} -fno-sanitize-recover=all)
endif()
