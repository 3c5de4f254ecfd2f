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

# candela_add_test(NAME SOURCES...): one gtest executable per area, registered with ctest.
function(candela_add_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE candela GTest::gtest GTest::gtest_main)
  target_compile_options(${name} PRIVATE ${CANDELA_TEST_OPT})
  add_dependencies(candela_unit_tests ${name})
  target_compile_definitions(${name} PRIVATE
    CANDELA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    CANDELA_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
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
