cmake_minimum_required(VERSION 3.25)
project(mvcs VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra -Wno-unused-parameter)

find_package(PkgConfig REQUIRED)
pkg_check_modules(LMDB REQUIRED IMPORTED_TARGET lmdb)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
pkg_check_modules(CRYPTOPP REQUIRED IMPORTED_TARGET libcrypto++)
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(NANOFLANN REQUIRED IMPORTED_TARGET nanoflann)
pkg_check_modules(EIGEN REQUIRED IMPORTED_TARGET eigen3)
find_package(CLI11 REQUIRED)
find_package(PNG REQUIRED)
find_package(GTest REQUIRED)

find_package(Threads REQUIRED)

# Sources are globbed per folder: one folder, one namespace, one library. The
# algorithm cores live in subfolders of core/ (core/matching, core/depgraph,
# core/render), each its own namespace, all in mvcs_core.
file(GLOB_RECURSE MVCS_CORE_SOURCES CONFIGURE_DEPENDS core/*.cpp)
add_library(mvcs_core STATIC ${MVCS_CORE_SOURCES})
target_include_directories(mvcs_core PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(mvcs_core PUBLIC PkgConfig::NANOFLANN PkgConfig::EIGEN PkgConfig::OSMESA PNG::PNG Threads::Threads)

file(GLOB MVCS_OBJECTS_SOURCES CONFIGURE_DEPENDS objects/*.cpp)
add_library(mvcs_objects STATIC ${MVCS_OBJECTS_SOURCES})
target_link_libraries(mvcs_objects PUBLIC mvcs_core PkgConfig::CRYPTOPP PkgConfig::ZSTD PkgConfig::XXHASH)

file(GLOB_RECURSE MVCS_VCS_SOURCES CONFIGURE_DEPENDS vcs/*.cpp)
add_library(mvcs_vcs STATIC ${MVCS_VCS_SOURCES})
target_link_libraries(mvcs_vcs PUBLIC mvcs_objects PkgConfig::LMDB)

file(GLOB MVCS_COMMAND_SOURCES CONFIGURE_DEPENDS commands/*.cpp)
add_executable(mvcs ${MVCS_COMMAND_SOURCES})
target_link_libraries(mvcs PRIVATE mvcs_vcs CLI11::CLI11)

enable_testing()
file(GLOB_RECURSE MVCS_TEST_SOURCES CONFIGURE_DEPENDS tests/*.cpp)
add_executable(mvcs_tests ${MVCS_TEST_SOURCES})
target_link_libraries(mvcs_tests PRIVATE mvcs_vcs GTest::gtest GTest::gtest_main)
target_compile_definitions(mvcs_tests PRIVATE
  MVCS_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared"
  MVCS_BINARY="$<TARGET_FILE:mvcs>"
  MVCS_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(mvcs_tests mvcs)
include(GoogleTest)
gtest_discover_tests(mvcs_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

file(GLOB MVCS_BENCH_SOURCES CONFIGURE_DEPENDS bench/*.cpp)
foreach(src ${MVCS_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE mvcs_vcs)
  target_compile_definitions(${name} PRIVATE MVCS_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared")
endforeach()

# Issue 6: steps.jsonl (import-sequence) is read with nlohmann/json (docs/dependencies.md).
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(mvcs_vcs PUBLIC nlohmann_json::nlohmann_json)
