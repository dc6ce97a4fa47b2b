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
pkg_check_modules(LZMA REQUIRED IMPORTED_TARGET liblzma)
pkg_check_modules(CRYPTOPP REQUIRED libcrypto++)
# Crypto++ linked statically: as a shared library its ~30,000 symbol relocations cost
# every command about 5 ms of start-up (docs/benchmarks.md, issue 13's status figures).
find_library(CRYPTOPP_ARCHIVE NAMES libcryptopp.a libcrypto++.a HINTS ${CRYPTOPP_LIBRARY_DIRS} REQUIRED)
add_library(cryptopp_static STATIC IMPORTED)
set_target_properties(cryptopp_static PROPERTIES IMPORTED_LOCATION ${CRYPTOPP_ARCHIVE}
  INTERFACE_INCLUDE_DIRECTORIES "${CRYPTOPP_INCLUDE_DIRS}")
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)
# OSMesa for its headers only: core/render loads the library itself when it first draws.
pkg_check_modules(OSMESA REQUIRED osmesa)
pkg_check_modules(NANOFLANN REQUIRED IMPORTED_TARGET nanoflann)
find_package(CLI11 REQUIRED)
find_package(PNG REQUIRED)
find_package(Threads REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(OpenMesh REQUIRED CONFIG)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

# ---------------------------------------------------------------------------------
# Layers. Each folder below is one static library, and it sees only the headers of the
# folders it may include: its compiler gets an include view (a directory of symbolic
# links in the build tree) holding exactly those folders' headers, not the source root.
# An include that goes up a layer is "No such file or directory" at compile time, and a
# call that goes up is an undefined symbol at link time, since a library links only the
# layers below it. docs/architecture.md draws the layers.
#
# Namespaces: core/ and each of its subfolders is a namespace (mvcs::core,
# mvcs::core::matching, ...); objects/ is mvcs::objects; commands/ is mvcs::commands.
# The vcs/ layer folders share one namespace, mvcs::vcs: a layer is a dependency
# boundary the build enforces, not a naming scope, so a function keeps its name if it
# moves between layers.
# ---------------------------------------------------------------------------------

# mvcs_layer(NAME DIRS folder... MAY_INCLUDE folder... LINKS target...)
# Builds NAME from the .cpp files of DIRS; its sources may include the headers of DIRS
# and of MAY_INCLUDE (each folder's own files, not its subfolders).
function(mvcs_layer name)
  cmake_parse_arguments(L "" "" "DIRS;MAY_INCLUDE;LINKS" ${ARGN})
  set(sources "")
  foreach(dir ${L_DIRS})
    file(GLOB dir_sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/${dir}/*.cpp)
    list(APPEND sources ${dir_sources})
  endforeach()
  add_library(${name} STATIC ${sources})
  set(view ${CMAKE_BINARY_DIR}/include-views/${name})
  file(REMOVE_RECURSE ${view})
  foreach(dir ${L_DIRS} ${L_MAY_INCLUDE})
    file(GLOB headers LIST_DIRECTORIES false CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/${dir}/*.h)
    file(MAKE_DIRECTORY ${view}/${dir})
    foreach(h ${headers})
      get_filename_component(base ${h} NAME)
      file(CREATE_LINK ${h} ${view}/${dir}/${base} SYMBOLIC)
    endforeach()
  endforeach()
  target_include_directories(${name} PRIVATE ${view})
  target_link_libraries(${name} PUBLIC ${L_LINKS})
endfunction()

set(CORE_DIRS core core/layout core/geometry core/spatial core/distance core/matching core/merge core/depgraph core/meshflow core/crosscomp)

# Mesh I/O, geometry and the algorithm cores: pure functions over plain data.
mvcs_layer(mvcs_core DIRS ${CORE_DIRS}
  LINKS PkgConfig::NANOFLANN Threads::Threads Eigen3::Eigen)
# Offscreen pictures (libpng; OSMesa and GL are dlopened on the first picture, so that
# commands that draw nothing do not load LLVM: core/render/OsMesaLibrary.h).
mvcs_layer(mvcs_render DIRS core/render MAY_INCLUDE ${CORE_DIRS}
  LINKS mvcs_core PNG::PNG ${CMAKE_DL_LIBS})
target_include_directories(mvcs_render SYSTEM PRIVATE ${OSMESA_INCLUDE_DIRS})
# The halfedge view of a mesh (OpenMesh), derived for lint and never stored: only what
# checks a mesh against halfedge tools links it.
mvcs_layer(mvcs_halfedge DIRS core/halfedge MAY_INCLUDE ${CORE_DIRS}
  LINKS mvcs_core OpenMeshCore)
# Object kinds, encodings and hashes.
mvcs_layer(mvcs_objects DIRS objects MAY_INCLUDE ${CORE_DIRS}
  LINKS mvcs_core cryptopp_static PkgConfig::ZSTD PkgConfig::XXHASH)

set(VCS_BELOW ${CORE_DIRS} objects)
mvcs_layer(mvcs_vcs_base DIRS vcs/base MAY_INCLUDE ${VCS_BELOW}
  LINKS mvcs_objects)
mvcs_layer(mvcs_vcs_store DIRS vcs/store MAY_INCLUDE ${VCS_BELOW} vcs/base
  LINKS mvcs_vcs_base PkgConfig::LMDB PkgConfig::LZMA nlohmann_json::nlohmann_json)
mvcs_layer(mvcs_vcs_repo DIRS vcs/repo MAY_INCLUDE ${VCS_BELOW} vcs/base vcs/store
  LINKS mvcs_vcs_store)
mvcs_layer(mvcs_vcs_worktree DIRS vcs/worktree MAY_INCLUDE ${VCS_BELOW} vcs/base vcs/store vcs/repo
  LINKS mvcs_vcs_repo)
mvcs_layer(mvcs_vcs_history DIRS vcs/history
  MAY_INCLUDE ${VCS_BELOW} vcs/base vcs/store vcs/repo vcs/worktree
  LINKS mvcs_vcs_worktree)
mvcs_layer(mvcs_vcs_ops DIRS vcs/ops
  MAY_INCLUDE ${VCS_BELOW} core/halfedge vcs/base vcs/store vcs/repo vcs/worktree vcs/history
  LINKS mvcs_vcs_history mvcs_halfedge nlohmann_json::nlohmann_json)
mvcs_layer(mvcs_vcs_remote DIRS vcs/remote
  MAY_INCLUDE ${VCS_BELOW} vcs/base vcs/store vcs/repo vcs/worktree vcs/history vcs/ops
  LINKS mvcs_vcs_ops)
# The composed pictures of the history and merge layers (blame, merge, summary sheets).
mvcs_layer(mvcs_vcs_pictures DIRS vcs/pictures
  MAY_INCLUDE ${VCS_BELOW} core/render vcs/base vcs/store vcs/repo vcs/worktree vcs/history vcs/ops
  LINKS mvcs_vcs_ops mvcs_render)

# The command-line tool: one file per command, on top of every layer.
file(GLOB MVCS_COMMAND_SOURCES CONFIGURE_DEPENDS commands/*.cpp)
add_executable(mvcs ${MVCS_COMMAND_SOURCES})
target_include_directories(mvcs PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(mvcs PRIVATE mvcs_vcs_remote mvcs_vcs_pictures CLI11::CLI11)
set(MVCS_ALL_LAYERS mvcs_vcs_remote mvcs_vcs_pictures)
# The bash completion script and the man pages are generated by the binary itself from
# its commands' CLI11 definitions, right after it links, so they cannot drift from it
# (commands/BashCompletion.h, commands/ManPages.h). `cmake --install build` installs all.
set(MVCS_GENERATED_SHARE ${CMAKE_BINARY_DIR}/share)
add_custom_command(TARGET mvcs POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E make_directory ${MVCS_GENERATED_SHARE}/bash-completion/completions
  COMMAND sh -c "\"$1\" completion bash > \"$2\"" sh $<TARGET_FILE:mvcs>
          ${MVCS_GENERATED_SHARE}/bash-completion/completions/mvcs
  COMMAND $<TARGET_FILE:mvcs> help -q --man ${MVCS_GENERATED_SHARE}/man/man1
  VERBATIM)
install(TARGETS mvcs RUNTIME DESTINATION bin)
add_subdirectory(integrations/blender)
install(FILES ${MVCS_GENERATED_SHARE}/bash-completion/completions/mvcs DESTINATION share/bash-completion/completions)
install(DIRECTORY ${MVCS_GENERATED_SHARE}/man/man1 DESTINATION share/man)

# The test suite needs GoogleTest, which only `scripts/setup.sh --tests` installs: the tool
# configures and builds without it (`cmake --build build --target mvcs`), and ctest then
# fails with one test that says what to install rather than finding nothing to run.
enable_testing()
find_package(GTest QUIET)
if(GTest_FOUND)
  file(GLOB_RECURSE MVCS_TEST_SOURCES CONFIGURE_DEPENDS tests/*.cpp)
  add_executable(mvcs_tests ${MVCS_TEST_SOURCES})
  target_include_directories(mvcs_tests PRIVATE ${CMAKE_SOURCE_DIR})
  target_link_libraries(mvcs_tests PRIVATE ${MVCS_ALL_LAYERS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(mvcs_tests PRIVATE
    MVCS_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared"
    MVCS_BINARY="$<TARGET_FILE:mvcs>"
    MVCS_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  add_dependencies(mvcs_tests mvcs)
  include(GoogleTest)
  gtest_discover_tests(mvcs_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
else()
  message(STATUS "GoogleTest not found: the test suite is not built (bash scripts/setup.sh --tests installs it)")
  add_test(NAME googletest_missing COMMAND sh -c
    "echo 'GoogleTest is not installed: run bash scripts/setup.sh --tests, then cmake again' >&2; exit 1")
endif()

# The Blender add-on's tests run in Blender itself (label blender).
add_subdirectory(tests/integrations/blender)

file(GLOB MVCS_BENCH_SOURCES CONFIGURE_DEPENDS bench/*.cpp)
foreach(src ${MVCS_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${MVCS_ALL_LAYERS})
  target_compile_definitions(${name} PRIVATE MVCS_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared")
endforeach()
