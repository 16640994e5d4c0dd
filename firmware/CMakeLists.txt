# The joint modules' firmware (docs/embedded.md): one image per target, built with the cross
# toolchain (cmake/arm-none-eabi.cmake), from the same controller sources the host uses
# (src/controllers: the C interface and the gains' checks; the laws are header templates).
#   m4f: Cortex-M4F (QEMU mps2-an386), single-precision FPU: the laws in float
#   m7:  Cortex-M7 (QEMU mps2-an500), double-precision FPU: the laws in double
# The main build runs this as an ExternalProject when arm-none-eabi-gcc is found; by itself:
#   cmake -S firmware -B build-fw -DCMAKE_TOOLCHAIN_FILE=cmake/arm-none-eabi.cmake && cmake --build build-fw
# Outputs in MRM_FIRMWARE_OUTPUT_DIR: mrm_joint_{m4f,m7}.elf, their size reports
# (arm-none-eabi-size), and build_joint_image_{m4f,m7}.sh, which links an image with a config
# compiled in (an `mrm-ftc export-firmware` header).
cmake_minimum_required(VERSION 3.25)
project(mrm_firmware LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 11)
set(CMAKE_C_EXTENSIONS ON)  # startup.c's vector table uses a range designator
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_C_FLAGS_RELEASE "")  # the optimisation flags are the firmware's own, below
set(CMAKE_CXX_FLAGS_RELEASE "")

get_filename_component(MRM_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/.. ABSOLUTE)
set(MRM_FIRMWARE_OUTPUT_DIR ${CMAKE_BINARY_DIR} CACHE PATH "Where the images go")
# Eigen is header-only and the same for every target: the host's copy.
find_path(MRM_EIGEN_INCLUDE_DIR Eigen/Core PATHS /usr/include/eigen3 /usr/local/include/eigen3
          NO_CMAKE_FIND_ROOT_PATH REQUIRED)
find_program(MRM_ARM_SIZE arm-none-eabi-size REQUIRED)
find_program(MRM_ARM_NM arm-none-eabi-nm REQUIRED)

set(controller_sources ${MRM_SOURCE_DIR}/src/controllers/joint_controller_c.cpp
    ${MRM_SOURCE_DIR}/src/controllers/nn_itsmc_law.cpp ${MRM_SOURCE_DIR}/src/controllers/pid_smc_gains.cpp
    ${MRM_SOURCE_DIR}/src/controllers/nftsmc_gains.cpp ${MRM_SOURCE_DIR}/src/controllers/pd_jtf_gains.cpp)

set(cpu_m4f -mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16)
set(cpu_m7 -mcpu=cortex-m7 -mthumb -mfloat-abi=hard -mfpu=fpv5-d16)
# -O2; no a*b+c fused into one rounding (the host's GCC does not fuse either: the M7's double
# results can then equal the host's bit for bit); no exceptions, RTTI or thread-safe statics;
# every function and object in its own section, so that --gc-sections drops what is not called.
set(common_flags -O2 -g -ffp-contract=off -ffunction-sections -fdata-sections -Wall -Wextra -Werror
    -DNDEBUG -DEIGEN_NO_DEBUG)
set(cxx_flags -fno-exceptions -fno-rtti -fno-threadsafe-statics -fno-use-cxa-atexit)
set(link_flags -nostartfiles -T${CMAKE_CURRENT_SOURCE_DIR}/mps2.ld -Wl,--gc-sections --specs=nosys.specs)

foreach(target m4f m7)
  set(cpu ${cpu_${target}})
  set(defs)
  if(target STREQUAL "m4f")
    set(defs MRM_JC_SINGLE_PRECISION)
  endif()
  add_library(mrm_jc_${target} STATIC ${controller_sources})
  target_include_directories(mrm_jc_${target} PUBLIC ${MRM_SOURCE_DIR}/include ${MRM_EIGEN_INCLUDE_DIR})
  target_compile_definitions(mrm_jc_${target} PUBLIC ${defs})
  target_compile_options(mrm_jc_${target} PRIVATE ${cpu} ${common_flags} $<$<COMPILE_LANGUAGE:CXX>:${cxx_flags}>)

  set(image mrm_joint_${target})
  add_executable(${image} ${CMAKE_CURRENT_SOURCE_DIR}/startup.c ${CMAKE_CURRENT_SOURCE_DIR}/joint_main.c)
  set_target_properties(${image} PROPERTIES SUFFIX ".elf" RUNTIME_OUTPUT_DIRECTORY ${MRM_FIRMWARE_OUTPUT_DIR}
                                            LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mps2.ld)
  target_compile_options(${image} PRIVATE ${cpu} ${common_flags})
  target_link_options(${image} PRIVATE ${cpu} ${link_flags} -Wl,-Map=${MRM_FIRMWARE_OUTPUT_DIR}/${image}.map)
  target_link_libraries(${image} PRIVATE mrm_jc_${target} m)
  # The image's sizes, and the check that nothing the firmware must not do was linked in.
  add_custom_command(TARGET ${image} POST_BUILD
    COMMAND ${CMAKE_COMMAND} -DIMAGE=$<TARGET_FILE:${image}> -DSIZE=${MRM_ARM_SIZE} -DNM=${MRM_ARM_NM}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_image.cmake
    VERBATIM)

  # Test images (m4f only): a firmware that hangs, and one that faults, after 100 updates.
  if(target STREQUAL "m4f")
    foreach(failure hang fault)
      set(test_image mrm_joint_test_${failure}_${target})
      add_executable(${test_image} ${CMAKE_CURRENT_SOURCE_DIR}/startup.c ${CMAKE_CURRENT_SOURCE_DIR}/joint_main.c)
      set_target_properties(${test_image} PROPERTIES SUFFIX ".elf" RUNTIME_OUTPUT_DIRECTORY ${MRM_FIRMWARE_OUTPUT_DIR}/test)
      target_compile_options(${test_image} PRIVATE ${cpu} ${common_flags})
      target_compile_definitions(${test_image} PRIVATE MRM_FIRMWARE_TEST_FAIL_AFTER=100
                                 MRM_FIRMWARE_TEST_FAIL=$<IF:$<STREQUAL:${failure},hang>,1,2>)
      target_link_options(${test_image} PRIVATE ${cpu} ${link_flags})
      target_link_libraries(${test_image} PRIVATE mrm_jc_${target} m)
    endforeach()
  endif()

  # A script that links this target's image with a config compiled in (the same flags).
  string(JOIN " " cpu_text ${cpu})
  string(JOIN " " common_text ${common_flags})
  string(JOIN " " link_text ${link_flags})
  set(defs_text "")
  foreach(d ${defs})
    string(APPEND defs_text " -D${d}")
  endforeach()
  set(BUILD_C_COMPILER ${CMAKE_C_COMPILER})
  set(BUILD_FLAGS "${cpu_text} ${common_text}${defs_text} -I${MRM_SOURCE_DIR}/include -I${CMAKE_CURRENT_SOURCE_DIR}")
  set(BUILD_LINK_FLAGS "${cpu_text} ${link_text}")
  set(BUILD_SOURCES "${CMAKE_CURRENT_SOURCE_DIR}/startup.c ${CMAKE_CURRENT_SOURCE_DIR}/joint_main.c")
  set(BUILD_TARGET ${target})
  configure_file(${CMAKE_CURRENT_SOURCE_DIR}/build_joint_image.sh.in ${CMAKE_BINARY_DIR}/build_joint_image_${target}.sh.in
                 @ONLY)
  file(GENERATE OUTPUT ${MRM_FIRMWARE_OUTPUT_DIR}/build_joint_image_${target}.sh
       INPUT ${CMAKE_BINARY_DIR}/build_joint_image_${target}.sh.in FILE_PERMISSIONS OWNER_READ OWNER_WRITE
       OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
  set(lib_mrm_jc_${target} $<TARGET_FILE:mrm_jc_${target}>)
endforeach()
