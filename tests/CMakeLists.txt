find_package(GTest REQUIRED)
include(GoogleTest)

# How the test sources themselves are optimised (the library keeps the build type's flags): their
# code sets scenes up and checks numbers, the hot loops run in the library. Compiling them at -O1
# (Release) and -O0 (the sanitizer build, whose library is -O1) instead of -O3 cuts the time CI
# spends compiling them by about 40 % (Release) and 60 % (ASan + UBSan).
if(CANDELA_SANITIZE)
  set(CANDELA_TEST_OPT -O0)
else()
  set(CANDELA_TEST_OPT -O1)
endif()

# Every executable whose tests carry the label `unit`: `cmake --build B --target candela_unit_tests`
# builds just them (scripts/sanitize.sh, which runs `ctest -L unit`).
add_custom_target(candela_unit_tests)

# The flags every test executable compiles with (and the precompiled header's target, which must
# have the same ones for REUSE_FROM).
function(candela_test_flags target)
  target_link_libraries(${target} PRIVATE candela GTest::gtest GTest::gtest_main)
  target_compile_options(${target} PRIVATE ${CANDELA_TEST_OPT} ${CANDELA_TEST_PCH_OPT})
  target_compile_definitions(${target} PRIVATE
    CANDELA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    CANDELA_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
endfunction()

# One precompiled header (test_pch.h), built once and used by every executable of
# candela_add_test. -DCANDELA_TEST_PCH=OFF compiles each test file from its own includes.
option(CANDELA_TEST_PCH "Compile the tests with one precompiled header" ON)
if(CANDELA_TEST_PCH)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # Through a precompiled header g++ 12 reports its -Warray-bounds and -Wstringop-overflow
    # false positives inside libstdc++'s std::string operator+ (a memcpy "out of the bounds
    # [0, 32]" of the small-string buffer), which it hides as a system header's without one.
    # Three test files hit them; the tests leave those two warnings out under g++ (the library
    # keeps them, and so do the test executables built without the header).
    set(CANDELA_TEST_PCH_OPT -Wno-array-bounds -Wno-stringop-overflow)
  endif()
  add_library(candela_test_pch OBJECT ${CMAKE_CURRENT_SOURCE_DIR}/test_pch.cpp)
  candela_test_flags(candela_test_pch)
  target_precompile_headers(candela_test_pch PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/test_pch.h)
endif()

# candela_add_test(NAME SOURCES...): one gtest executable per area, registered with ctest.
function(candela_add_test name)
  add_executable(${name} ${ARGN})
  candela_test_flags(${name})
  if(CANDELA_TEST_PCH)
    target_precompile_headers(${name} REUSE_FROM candela_test_pch)
  endif()
  add_dependencies(candela_unit_tests ${name})
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS unit)
endfunction()

# Each area lists its own tests.
foreach(area unit analytic)
  file(GLOB area_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/*.cmake)
  foreach(f ${area_files})
    include(${f})
  endforeach()
endforeach()
include(${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_tests.cmake OPTIONAL)

# No folder of src/candela includes a higher layer (docs/ARCHITECTURE.md, "Layers").
add_test(NAME layers
         COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check_layers.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(layers PROPERTIES LABELS unit)

include(${CMAKE_CURRENT_SOURCE_DIR}/gl/gl.cmake)

# The ThreadSanitizer run's self-check (scripts/sanitize.sh tsan): a deliberate race that TSan
# must report. Not a ctest test: it is meant to fail.
if(CANDELA_SANITIZE_THREAD)
  add_executable(tsan_canary ${CMAKE_CURRENT_SOURCE_DIR}/tsan/tsan_canary.cpp)
  target_link_libraries(tsan_canary PRIVATE candela)
endif()
