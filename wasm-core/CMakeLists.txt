# Native build of the WebAssembly core's sources, for fast C++ tests (doctest).
cmake_minimum_required(VERSION 3.16)
project(hedgehog_core CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_path(DOCTEST_INCLUDE_DIR doctest/doctest.h REQUIRED)

file(GLOB_RECURSE CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(hedgehog_core STATIC ${CORE_SOURCES})
target_include_directories(hedgehog_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(hedgehog_core PUBLIC Eigen3::Eigen)
target_compile_options(hedgehog_core PRIVATE -Wall -Wextra)

enable_testing()
file(GLOB TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/*_test.cpp)
add_executable(core_tests tests/main.cpp ${TEST_SOURCES})
target_include_directories(core_tests PRIVATE ${DOCTEST_INCLUDE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/tests)
target_link_libraries(core_tests PRIVATE hedgehog_core)
target_compile_definitions(core_tests PRIVATE
  HEDGEHOG_VECTORS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../shared/spec/vectors"
  HEDGEHOG_PUBLIC_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../public")
add_test(NAME core_tests COMMAND core_tests)
