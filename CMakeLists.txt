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
find_package(xsimd 8 REQUIRED)  # the batched plant's lanes (docs/performance.md, "Episodes in lockstep")
# URDF robots (src/io/urdf_robot.cpp): Debian's liburdfdom-dev ships urdfdom-config.cmake.
find_package(urdfdom REQUIRED)
find_package(Boost 1.74 REQUIRED)  # Boost.Math (header-only): the campaign statistics
# pagmo2 (Debian libpagmo-dev): the optimisers of `mrm-ftc tune` (src/tuning/optimizer.cpp).
find_package(Pagmo REQUIRED)

# MuJoCo (Debian libmujoco-dev): the optional plant engine mrm::mujoco (src/mujoco/, a scenario's
# plant: {engine: mujoco}) and the independent reference simulator for tests and benchmarks.
# Debian's mujocoConfig.cmake names a qhull include directory that its -dev package does not
# install, so the library is found directly instead of through that config file.
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
find_library(MUJOCO_LIBRARY mujoco)
if(MUJOCO_INCLUDE_DIR AND MUJOCO_LIBRARY)
  add_library(mrm_mujoco_lib INTERFACE)  # the library itself; mrm_mujoco is our layer on it
  target_include_directories(mrm_mujoco_lib INTERFACE ${MUJOCO_INCLUDE_DIR})
  target_link_libraries(mrm_mujoco_lib INTERFACE ${MUJOCO_LIBRARY})
  set(MRM_HAVE_MUJOCO ON)
else()
  set(MRM_HAVE_MUJOCO OFF)
  message(WARNING "MuJoCo (libmujoco-dev) not found: no MuJoCo plant (plant: {engine: mujoco}), and the "
                  "independent-reference tests and comparisons are not built")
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

# ---- The library, in layers (docs/architecture.md): each target links only the ones below it. ----
#   mrm::core         source locations, InputError, text helpers, data directories, the thread pool
#   mrm::controllers  the joint-controller interfaces and the paper's laws: Eigen alone
#   mrm::sim          multibody, plant (muParser for expressions), simulation
#   mrm::io           every file loader (yaml-cpp, urdfdom)
#   mrm::experiments  output, campaign, study, pil (nlohmann-json, Boost.Math)
#   mrm::tuning       tuning (pagmo2: its libraries' static data cost every program that links
#                     them ~65 ms CPU at start-up, so mrm-ftc leaves them to mrm-ftc-tune)
#   mrm::mrm          all of them
# The version, in one place (this file's project()), for the code: mrm/version.hpp.
configure_file(cmake/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/include/mrm/version.hpp @ONLY)
set(MRM_LAYER_TARGETS mrm_core mrm_controllers mrm_sim mrm_io mrm_experiments mrm_tuning)
function(mrm_add_layer target export_name)
  set(sources)
  foreach(dir ${ARGN})
    file(GLOB dir_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${dir}/*.cpp)
    list(APPEND sources ${dir_sources})
  endforeach()
  add_library(${target} STATIC ${sources})
  add_library(mrm::${export_name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${export_name} POSITION_INDEPENDENT_CODE ON)
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
    $<INSTALL_INTERFACE:include>)
  target_link_libraries(${target} PRIVATE $<BUILD_INTERFACE:mrm_warnings>)
  if(MRM_TEST_INJECT_ALLOC)
    target_compile_definitions(${target} PRIVATE MRM_TEST_INJECT_ALLOC)
  endif()
endfunction()

mrm_add_layer(mrm_core core core)
# The source revision and build type (mrm/core/build_info.hpp), in one generated file rewritten
# only when it changes (cmake/write_build_info.cmake): written now and checked at every build.
set(MRM_BUILD_INFO_CPP ${CMAKE_CURRENT_BINARY_DIR}/generated/build_info.cpp)
set(MRM_BUILD_INFO_COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR} -DOUT=${MRM_BUILD_INFO_CPP}
  -DBUILD_TYPE=${CMAKE_BUILD_TYPE} -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/write_build_info.cmake)
execute_process(COMMAND ${MRM_BUILD_INFO_COMMAND})
add_custom_target(mrm_build_info ALL COMMAND ${MRM_BUILD_INFO_COMMAND} BYPRODUCTS ${MRM_BUILD_INFO_CPP}
  COMMENT "Recording the source revision (cmake/write_build_info.cmake)" VERBATIM)
target_sources(mrm_core PRIVATE ${MRM_BUILD_INFO_CPP})
add_dependencies(mrm_core mrm_build_info)
target_link_libraries(mrm_core PRIVATE fmt::fmt ${CMAKE_DL_LIBS})
mrm_add_layer(mrm_controllers controllers controllers)
target_link_libraries(mrm_controllers PUBLIC Eigen3::Eigen)
mrm_add_layer(mrm_sim sim multibody plant simulation)
# The batched articulated-body kernels (src/multibody/batched_aba_*.cpp), one translation unit per
# instruction set, dispatched at run time (include/mrm/multibody/batched_dynamics.hpp). Each is
# compiled with -ffp-contract=off: GCC would otherwise fuse a * b + c into an FMA on AVX2/AVX-512
# targets, and a lane's bytes would differ from the scalar path's (which has no FMA on x86-64).
# (-mfma beside -mavx512f only because Eigen's headers refuse AVX-512 without it.)
set_source_files_properties(src/multibody/batched_aba_sse2.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
set_source_files_properties(src/multibody/batched_aba_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-ffp-contract=off")
set_source_files_properties(src/multibody/batched_aba_avx512.cpp PROPERTIES COMPILE_OPTIONS "-mavx512f;-mfma;-ffp-contract=off")
# The batched plant's lane arithmetic (src/plant/batched_plant_*.cpp): the same, for the same reason.
set_source_files_properties(src/plant/batched_plant_sse2.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
set_source_files_properties(src/plant/batched_plant_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-ffp-contract=off")
set_source_files_properties(src/plant/batched_plant_avx512.cpp PROPERTIES COMPILE_OPTIONS "-mavx512f;-mfma;-ffp-contract=off")
# Headers only (xsimd's CMake target would also link xtl, which Debian's package does not need).
target_include_directories(mrm_sim SYSTEM PRIVATE $<TARGET_PROPERTY:xsimd,INTERFACE_INCLUDE_DIRECTORIES>)
target_link_libraries(mrm_sim PUBLIC mrm_core mrm_controllers Eigen3::Eigen PRIVATE muparser::muparser fmt::fmt ${CMAKE_DL_LIBS})
if(MRM_HAVE_MUJOCO)
  # mrm::mujoco, the optional MuJoCo plant: between sim and io (the scenario loader loads the MJCF).
  mrm_add_layer(mrm_mujoco mujoco mujoco)
  target_link_libraries(mrm_mujoco PUBLIC mrm_sim mrm_mujoco_lib)
  list(APPEND MRM_LAYER_TARGETS mrm_mujoco)
endif()
mrm_add_layer(mrm_io io io)
target_link_libraries(mrm_io PUBLIC mrm_sim PRIVATE yaml-cpp urdfdom::urdfdom_model Boost::headers fmt::fmt)
if(MRM_HAVE_MUJOCO)
  target_link_libraries(mrm_io PUBLIC mrm_mujoco)
  target_compile_definitions(mrm_io PRIVATE MRM_HAVE_MUJOCO)
endif()
mrm_add_layer(mrm_experiments experiments output campaign study pil)
target_link_libraries(mrm_experiments PUBLIC mrm_io PRIVATE nlohmann_json::nlohmann_json Boost::headers fmt::fmt)
mrm_add_layer(mrm_tuning tuning tuning)
target_link_libraries(mrm_tuning PUBLIC mrm_experiments
  PRIVATE nlohmann_json::nlohmann_json Boost::headers Pagmo::pagmo fmt::fmt)
add_library(mrm INTERFACE)
add_library(mrm::mrm ALIAS mrm)
target_link_libraries(mrm INTERFACE mrm_tuning)

include(GNUInstallDirs)
# Shipped data (models/, scenarios/, scripts/) is found next to the program (mrm/core/data_dirs.hpp):
# the build tree gets the installed layout BUILD/share/mrm/* as links to the source directories,
# so that no source path is compiled into anything; only the configured install directory is,
# as the last resort for programs of one's own (and only into the one file that reads it, so that
# every other object file is the same in any checkout and a compiler cache can share it).
set_source_files_properties(src/core/data_dirs.cpp PROPERTIES COMPILE_DEFINITIONS
  "MRM_INSTALLED_DATA_DIR=\"${CMAKE_INSTALL_FULL_DATADIR}/mrm\"")
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/share/mrm)
foreach(kind models scenarios scripts benchmarks)
  file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/${kind} ${CMAKE_BINARY_DIR}/share/mrm/${kind} SYMBOLIC)
endforeach()

# The layer check (cmake/check_layers.cmake): no header or source includes a layer above its own,
# nor a third-party library its layer does not link. Run at every build, so that an upward include
# fails the build; tests/CMakeLists.txt checks that a deliberate one does.
add_custom_target(mrm_layer_check ALL
  COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/check_layers.cmake
  COMMENT "Checking that every include runs downwards (cmake/check_layers.cmake)" VERBATIM)
foreach(layer ${MRM_LAYER_TARGETS})
  add_dependencies(${layer} mrm_layer_check)
endforeach()

# The command line: two programs from the same commands. mrm-ftc has every command but runs
# `tune` by exec'ing mrm-ftc-tune beside it (app/commands/tune_forward.cpp), so that it does not
# link pagmo2 (whose libraries' static initialisers cost ~65 ms CPU and ~0.25 s wall at every
# start, 1.5 % of a 4 s campaign; tests check mrm-ftc does not need libpagmo). mrm-ftc-tune is
# the same command line with the tuning layer linked and `tune` run in process.
add_library(mrm_cli_commands OBJECT app/commands/simulate.cpp app/commands/validate.cpp
            app/commands/export_mjcf.cpp app/commands/export_firmware.cpp app/commands/replay.cpp
            app/commands/pil.cpp app/commands/run_scenario.cpp app/commands/reproduce.cpp
            app/commands/campaign.cpp app/commands/progress.cpp app/commands/completion.cpp
            app/commands/argument_check.cpp app/commands/rerun.cpp app/commands/benchmark.cpp)
target_link_libraries(mrm_cli_commands PUBLIC mrm_experiments CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt
                      PRIVATE mrm_warnings)
# MPI (optional): `mpirun -n R mrm-ftc campaign ...` spreads a campaign's episodes over R ranks.
find_package(MPI COMPONENTS CXX)
if(MPI_CXX_FOUND)
  target_sources(mrm_cli_commands PRIVATE app/commands/campaign_mpi.cpp)
  target_link_libraries(mrm_cli_commands PUBLIC MPI::MPI_CXX)
else()
  target_sources(mrm_cli_commands PRIVATE app/commands/campaign_no_mpi.cpp)
  message(STATUS "MPI not found: campaigns run on threads only (install libopenmpi-dev for mpirun)")
endif()
add_executable(mrm-ftc app/main.cpp app/commands/tune_forward.cpp)
target_link_libraries(mrm-ftc PRIVATE mrm_cli_commands mrm_warnings)
add_executable(mrm-ftc-tune app/main.cpp app/commands/tune.cpp)
target_link_libraries(mrm-ftc-tune PRIVATE mrm_cli_commands mrm_tuning mrm_warnings)
add_dependencies(mrm-ftc mrm-ftc-tune)  # `mrm-ftc tune` needs it: build them together

# Bash completion, generated from the command line's definition (`mrm-ftc completion bash`).
set(MRM_BASH_COMPLETION ${CMAKE_BINARY_DIR}/share/bash-completion/completions/mrm-ftc)
add_custom_command(OUTPUT ${MRM_BASH_COMPLETION}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/share/bash-completion/completions
  COMMAND sh -c "\"$1\" completion bash > \"$2\"" sh $<TARGET_FILE:mrm-ftc> ${MRM_BASH_COMPLETION}
  DEPENDS mrm-ftc COMMENT "Generating the bash completion of mrm-ftc" VERBATIM)
add_custom_target(mrm_bash_completion ALL DEPENDS ${MRM_BASH_COMPLETION})

# The joint modules' firmware (firmware/, docs/embedded.md): built with the ARM cross toolchain as
# an ExternalProject into BUILD/share/mrm/firmware (where mrm-ftc pil and replay find it), when
# arm-none-eabi-gcc is installed (scripts/install_deps.sh installs it); without it the host build
# goes on and the firmware's tests are not registered.
option(MRM_BUILD_FIRMWARE "Build the joint modules' firmware when the ARM cross toolchain is found" ON)
set(MRM_FIRMWARE_DIR ${CMAKE_BINARY_DIR}/share/mrm/firmware)
set(MRM_HAVE_FIRMWARE OFF)
if(MRM_BUILD_FIRMWARE)
  find_program(MRM_ARM_GCC arm-none-eabi-gcc)
  find_program(MRM_QEMU_ARM qemu-system-arm)
  if(MRM_ARM_GCC)
    include(ExternalProject)
    set(fw_launcher)
    if(CMAKE_CXX_COMPILER_LAUNCHER)
      set(fw_launcher -DCMAKE_C_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
                      -DCMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER})
    endif()
    ExternalProject_Add(mrm_firmware
      SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/firmware
      BINARY_DIR ${CMAKE_BINARY_DIR}/firmware
      CMAKE_ARGS -DCMAKE_TOOLCHAIN_FILE=${CMAKE_CURRENT_SOURCE_DIR}/cmake/arm-none-eabi.cmake
                 -DMRM_FIRMWARE_OUTPUT_DIR=${MRM_FIRMWARE_DIR} ${fw_launcher}
      BUILD_ALWAYS ON
      INSTALL_COMMAND ""
      USES_TERMINAL_BUILD OFF)
    set(MRM_HAVE_FIRMWARE ON)
    if(NOT MRM_QEMU_ARM)
      message(WARNING "qemu-system-arm not found: the firmware is built but its replay and PIL tests are not run "
                      "(scripts/install_deps.sh installs qemu-system-arm)")
    endif()
  else()
    message(WARNING "arm-none-eabi-gcc not found: the joint modules' firmware and its tests are skipped "
                    "(scripts/install_deps.sh installs gcc-arm-none-eabi, libnewlib-arm-none-eabi, "
                    "libstdc++-arm-none-eabi-newlib and qemu-system-arm)")
  endif()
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
# Installed as components of find_package(mrm), one export set each (cmake/mrmConfig.cmake.in):
# find_package(mrm COMPONENTS controllers) finds Eigen and nothing else.
set(MRM_INSTALLED_LAYERS core controllers sim io experiments tuning)
if(MRM_HAVE_MUJOCO)
  install(TARGETS mrm_mujoco_lib EXPORT mrm-mujoco-targets)
  list(INSERT MRM_INSTALLED_LAYERS 3 mujoco)
endif()
foreach(layer ${MRM_INSTALLED_LAYERS})
  install(TARGETS mrm_${layer} EXPORT mrm-${layer}-targets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(EXPORT mrm-${layer}-targets NAMESPACE mrm:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mrm)
endforeach()
install(TARGETS mrm EXPORT mrm-mrm-targets)
install(EXPORT mrm-mrm-targets NAMESPACE mrm:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mrm)
install(TARGETS mrm-ftc mrm-ftc-tune RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/mrm DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/include/mrm/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/mrm)
install(DIRECTORY models scenarios benchmarks DESTINATION ${CMAKE_INSTALL_DATADIR}/mrm)
install(PROGRAMS scripts/plot_figures.py scripts/plot_campaign.py scripts/plot_tuning.py scripts/plot_benchmark.py DESTINATION ${CMAKE_INSTALL_DATADIR}/mrm/scripts)
install(FILES scripts/mrm_plot_style.py DESTINATION ${CMAKE_INSTALL_DATADIR}/mrm/scripts)
install(FILES ${MRM_BASH_COMPLETION} DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions)
configure_package_config_file(cmake/mrmConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/mrmConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mrm)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/mrmConfigVersion.cmake COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/mrmConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/mrmConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mrm)
