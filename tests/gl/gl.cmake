# The OpenGL backend (src/candela/gl/) against `local` and `radiosity`, headless through EGL
# surfaceless (DISPLAY cleared, as on CI). Label `gl`, not `unit`: under scripts/sanitize.sh's
# ASan + UBSan build these tests pass without a sanitizer error, but LeakSanitizer then reports
# 560 bytes in 10 allocations made from llvmpipe's JIT-compiled code (frames in no module; none in
# candela), so the sanitizer run, which takes `-L unit`, leaves them out.
function(candela_add_gl_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE candela GTest::gtest GTest::gtest_main OpenGL::OpenGL)
  target_compile_options(${name} PRIVATE ${CANDELA_TEST_OPT})
  target_compile_definitions(${name} PRIVATE CANDELA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS gl ENVIRONMENT "DISPLAY=")
endfunction()

candela_add_gl_test(gl_parity_test ${CMAKE_CURRENT_LIST_DIR}/gl_parity_test.cpp
                    ${CMAKE_CURRENT_LIST_DIR}/gl_fog_test.cpp)
candela_add_gl_test(gl_fixed_function_test ${CMAKE_CURRENT_LIST_DIR}/gl_fixed_function_test.cpp)
candela_add_gl_test(gl_radiosity_test ${CMAKE_CURRENT_LIST_DIR}/gl_radiosity_test.cpp)
candela_add_gl_test(native_emitter_gl_test ${CMAKE_CURRENT_LIST_DIR}/native_emitter_gl_test.cpp)
