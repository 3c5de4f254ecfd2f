# The mutation fuzzer of the example scenes (docs/RELIABILITY.md): 2000 mutants, about a minute
# in Release. Its own executable with the label `mutation`, not `unit`, so that the sanitizer
# build (scripts/sanitize.sh: ctest -L unit) neither builds nor runs it; scripts/test.sh's ctest
# runs it.
add_executable(scene_mutation_test ${CMAKE_CURRENT_LIST_DIR}/scene_mutation_test.cpp)
target_link_libraries(scene_mutation_test PRIVATE candela GTest::gtest GTest::gtest_main)
target_compile_options(scene_mutation_test PRIVATE ${CANDELA_TEST_OPT})
target_compile_definitions(scene_mutation_test PRIVATE CANDELA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(scene_mutation_test WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                     DISCOVERY_TIMEOUT 60 PROPERTIES LABELS mutation TIMEOUT 600)
