# A program of one's own built against an installed mrm (find_package(mrm)): tests/install_check.sh.
cmake_minimum_required(VERSION 3.25)
project(mrm_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(mrm REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE mrm::mrm)
