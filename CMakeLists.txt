cmake_minimum_required(VERSION 3.22)
project(candela VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(CANDELA_WERROR "Treat warnings as errors" OFF)
option(CANDELA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CANDELA_BUILD_TESTS "Build the tests" ON)
option(CANDELA_BUILD_BENCH "Build the benchmarks" ON)
option(CANDELA_SANITIZE_THREAD "Build with ThreadSanitizer (scripts/sanitize.sh tsan)" OFF)
# libFuzzer harnesses in fuzz/ (clang only; docs/RELIABILITY.md, scripts/fuzz.sh): the files of
# the library that read input (fuzz/coverage_allowlist.txt) carry libFuzzer's coverage
# instrumentation (fuzzer-no-link, src/candela/CMakeLists.txt), the tests do not. CI's ASan build
# (scripts/sanitize.sh) is such a build: it runs the unit tests and the fuzz targets.
option(CANDELA_FUZZ "Build the libFuzzer harnesses of fuzz/ (clang)" OFF)
# The Python module of python/ (docs/PYTHON.md): built when Debian's pybind11-dev and python3-dev
# are found, not in the sanitizer and fuzzing builds (a Python interpreter would have to preload
# their runtimes).
option(CANDELA_PYTHON "Build the Python module (python/, pybind11)" ON)

# The linker: lld where the compiler takes it (Debian's lld, installed by scripts/setup.sh), else
# the default. A build links about 50 executables (the tests, the fuzz targets, the CLI): lld
# links a test executable in 0.3 s instead of ld.bfd's 1.5 s (g++, Release) and 0.9 s instead of
# 2.9 s (clang, ASan + UBSan), which CI (two builds on 2 cores) feels (docs/PERFORMANCE.md,
# "Build and CI time").
option(CANDELA_LLD "Link with lld when the compiler accepts -fuse-ld=lld" ON)
if(CANDELA_LLD)
  include(CheckLinkerFlag)
  check_linker_flag(CXX "-fuse-ld=lld" CANDELA_HAVE_LLD)
  if(CANDELA_HAVE_LLD)
    add_link_options(-fuse-ld=lld)
  endif()
endif()

add_compile_options(-Wall -Wextra -Wpedantic)
if(CANDELA_WERROR)
  add_compile_options(-Werror)
endif()
if(CANDELA_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(CANDELA_SANITIZE_THREAD)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()
if(CANDELA_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "CANDELA_FUZZ needs clang++ (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
endif()

find_package(embree 3 REQUIRED)
find_package(TBB REQUIRED)
find_package(glm REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(OpenEXR REQUIRED)
find_package(tinyobjloader REQUIRED)
# OpenVDB (Debian libopenvdb-dev) for `grid` media read from .vdb files, used only by
# src/candela/scene/vdb_file.cpp. Debian's FindOpenVDB.cmake insists on Boost's compiled
# iostreams; the headers need only Boost's headers, Imath (from OpenEXR) and oneTBB.
find_path(OPENVDB_INCLUDE_DIR openvdb/openvdb.h REQUIRED)
find_library(OPENVDB_LIBRARY openvdb REQUIRED)
find_package(Boost REQUIRED)
find_package(Imath CONFIG REQUIRED)
add_library(OpenVDB::openvdb UNKNOWN IMPORTED)
set_target_properties(OpenVDB::openvdb PROPERTIES
  IMPORTED_LOCATION "${OPENVDB_LIBRARY}"
  INTERFACE_INCLUDE_DIRECTORIES "${OPENVDB_INCLUDE_DIR}"
  INTERFACE_LINK_LIBRARIES "Imath::Imath;TBB::tbb;Boost::headers")
# Interchange (DESIGN.md section 6): PLY and friends, Mitsuba's XML, glTF 2.0, Mitsuba's
# zlib-compressed .serialized meshes.
find_package(assimp REQUIRED)
find_package(pugixml REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(ZLIB REQUIRED)
find_package(Threads REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL GLX)
find_package(glfw3 3.3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
find_path(STB_INCLUDE_DIR stb_image_write.h PATH_SUFFIXES stb REQUIRED)

add_subdirectory(src/candela)
add_subdirectory(apps/candela)

if(CANDELA_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(CANDELA_PYTHON AND NOT CANDELA_SANITIZE AND NOT CANDELA_SANITIZE_THREAD AND NOT CANDELA_FUZZ)
  add_subdirectory(python)
endif()
if(CANDELA_FUZZ)
  add_subdirectory(fuzz)
endif()
if(CANDELA_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
