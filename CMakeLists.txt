cmake_minimum_required(VERSION 3.25)
project(mrm_ftc VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MRM_BUILD_TESTS "Build the test suite" ON)
option(MRM_BUILD_BENCH "Build the benchmarks (needs Google Benchmark; MuJoCo comparisons need libmujoco-dev)" ON)
option(MRM_BUILD_EXAMPLES "Build the examples" ON)
option(MRM_BUILD_PYTHON "Build the Python module mrm_ftc when pybind11 is found" ON)
# Test build only: puts a heap allocation into plant_step and every controller update
# (src/realtime_violation.hpp) so that scripts/check_realtime_tests.sh can show the real-time tests fail.
option(MRM_TEST_INJECT_ALLOC "Deliberately break the real-time contract (to check the tests catch it)" OFF)
include(cmake/sanitizers.cmake)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(muparser REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(fmt REQUIRED)
# URDF robots (src/io/urdf_robot.cpp): Debian's liburdfdom-dev ships urdfdom-config.cmake.
find_package(urdfdom REQUIRED)
find_package(Boost 1.74 REQUIRED)  # Boost.Math (header-only): the campaign statistics
# pagmo2 (Debian libpagmo-dev): the optimisers of `mrm-ftc tune` (src/tuning_optimizer.cpp).
find_package(Pagmo REQUIRED)

# MuJoCo (Debian libmujoco-dev) is the independent reference simulator for tests and benchmarks.
# Debian's mujocoConfig.cmake names a qhull include directory that its -dev package does not
# install, so the library is found directly instead of through that config file.
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
find_library(MUJOCO_LIBRARY mujoco)
if(MUJOCO_INCLUDE_DIR AND MUJOCO_LIBRARY)
  add_library(mrm_mujoco INTERFACE)
  target_include_directories(mrm_mujoco INTERFACE ${MUJOCO_INCLUDE_DIR})
  target_link_libraries(mrm_mujoco INTERFACE ${MUJOCO_LIBRARY})
  set(MRM_HAVE_MUJOCO ON)
else()
  set(MRM_HAVE_MUJOCO OFF)
  message(WARNING "MuJoCo (libmujoco-dev) not found: the independent-reference tests and comparisons are not built")
endif()

# GCC in ISO C++ mode never fuses a*b + c into one rounding; clang does by default (-ffp-contract=on,
# and folds such constants exactly), which moves results by an ulp and breaks exact checks.
# Off, so that a clang build (the sanitizer and fuzz builds) computes what the GCC build computes.
add_compile_options($<$<CXX_COMPILER_ID:Clang>:-ffp-contract=off>)

# Warnings as errors for the project's own targets only.
add_library(mrm_warnings INTERFACE)
# -Wno-restrict: GCC 12 reports false -Wrestrict positives inside std::string concatenation
# (GCC bug 105329), which would otherwise fail every file that builds a message.
target_compile_options(mrm_warnings INTERFACE -Wall -Wextra -Wpedantic -Werror
  $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)

file(GLOB MRM_SOURCES CONFIGURE_DEPENDS src/*.cpp src/io/*.cpp src/controllers/*.cpp src/plant/*.cpp)
add_library(mrm ${MRM_SOURCES})
add_library(mrm::mrm ALIAS mrm)
if(MRM_TEST_INJECT_ALLOC)
  target_compile_definitions(mrm PRIVATE MRM_TEST_INJECT_ALLOC)
endif()
target_include_directories(mrm PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(mrm PUBLIC Eigen3::Eigen PRIVATE Boost::headers yaml-cpp muparser::muparser nlohmann_json::nlohmann_json fmt::fmt urdfdom::urdfdom_model Pagmo::pagmo mrm_warnings)
include(GNUInstallDirs)
# Shipped data (models/, scenarios/, scripts/) is found next to the program (mrm/data_dirs.hpp):
# the build tree gets the installed layout BUILD/share/mrm/* as links to the source directories,
# so that no source path is compiled into anything; only the configured install directory is,
# as the last resort for programs of one's own (and only into the one file that reads it, so that
# every other object file is the same in any checkout and a compiler cache can share it).
set_source_files_properties(src/data_dirs.cpp PROPERTIES COMPILE_DEFINITIONS
  "MRM_INSTALLED_DATA_DIR=\"${CMAKE_INSTALL_FULL_DATADIR}/mrm\"")
target_link_libraries(mrm PRIVATE ${CMAKE_DL_LIBS})
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/share/mrm)
foreach(kind models scenarios scripts)
  file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/${kind} ${CMAKE_BINARY_DIR}/share/mrm/${kind} SYMBOLIC)
endforeach()
set_target_properties(mrm PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_executable(mrm-ftc app/mrm_ftc.cpp app/reproduce.cpp app/run_scenario.cpp app/campaign.cpp
               app/campaign_progress.cpp app/tune.cpp)
target_link_libraries(mrm-ftc PRIVATE mrm CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt mrm_warnings)
# MPI (optional): `mpirun -n R mrm-ftc campaign ...` spreads a campaign's episodes over R ranks.
find_package(MPI COMPONENTS CXX)
if(MPI_CXX_FOUND)
  target_sources(mrm-ftc PRIVATE app/campaign_mpi.cpp)
  target_link_libraries(mrm-ftc PRIVATE MPI::MPI_CXX)
else()
  target_sources(mrm-ftc PRIVATE app/campaign_no_mpi.cpp)
  message(STATUS "MPI not found: campaigns run on threads only (install libopenmpi-dev for mpirun)")
endif()

# The Python module: Debian's interpreter and its pybind11 (python3-pybind11, pybind11-dev).
if(MRM_BUILD_PYTHON)
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 COMPONENTS Interpreter Development)
  if(Python3_FOUND)
    find_package(pybind11 CONFIG)
  endif()
  if(Python3_FOUND AND pybind11_FOUND)
    set(MRM_HAVE_PYTHON ON)
  else()
    set(MRM_HAVE_PYTHON OFF)
    message(WARNING "pybind11 or Python 3 (python3-dev, pybind11-dev) not found: the Python module mrm_ftc is not built")
  endif()
endif()

if(MRM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MRM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(MRM_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(MRM_HAVE_PYTHON)
  add_subdirectory(python)
endif()
if(MRM_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()

include(CMakePackageConfigHelpers)
install(TARGETS mrm mrm_warnings EXPORT mrmTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS mrm-ftc RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/mrm DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY models scenarios DESTINATION ${CMAKE_INSTALL_DATADIR}/mrm)
install(PROGRAMS scripts/plot_figures.py scripts/plot_campaign.py scripts/plot_tuning.py DESTINATION ${CMAKE_INSTALL_DATADIR}/mrm/scripts)
install(EXPORT mrmTargets NAMESPACE mrm:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mrm)
configure_package_config_file(cmake/mrmConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/mrmConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mrm)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/mrmConfigVersion.cmake COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/mrmConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/mrmConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mrm)
