# A joint module's own program: it embeds one controller and links mrm::controllers alone
# (tests/install_check.sh). find_package must find Eigen and nothing else of the library's
# dependencies; install_check.sh then reads the compiler's dependency list of main.cpp.
cmake_minimum_required(VERSION 3.25)
project(mrm_controllers_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(mrm REQUIRED COMPONENTS controllers)
foreach(t fmt::fmt yaml-cpp muparser::muparser urdfdom::urdfdom_model Pagmo::pagmo nlohmann_json::nlohmann_json
          Boost::headers mrm::core mrm::sim mrm::io mrm::experiments mrm::tuning mrm::mrm)
  if(TARGET ${t})
    message(FATAL_ERROR "find_package(mrm COMPONENTS controllers) defined ${t}: it must find Eigen alone")
  endif()
endforeach()
add_executable(controllers_consumer main.cpp)
target_link_libraries(controllers_consumer PRIVATE mrm::controllers)
if(MRM_DELIBERATE_VIOLATION)  # install_check.sh: the check must fail on this build
  target_compile_definitions(controllers_consumer PRIVATE MRM_DELIBERATE_VIOLATION)
endif()
