# Instancing (docs/SCENE_FORMAT.md, "Objects and instances"): "objects" + "instance" shapes, traced
# through Embree instances, against the same scene with the copies written out.
candela_add_test(instancing_test ${CMAKE_CURRENT_LIST_DIR}/instancing_test.cpp)
# The `gl` integrator on the same scenes, headless through EGL surfaceless, labelled `gl` as the
# tests of tests/gl/gl.cmake are (that file defines candela_add_gl_test after this one runs).
if(TARGET OpenGL::OpenGL)
  add_executable(instancing_gl_test ${CMAKE_CURRENT_LIST_DIR}/instancing_test.cpp)
  target_link_libraries(instancing_gl_test PRIVATE candela GTest::gtest GTest::gtest_main
                        OpenGL::OpenGL)
  target_compile_options(instancing_gl_test PRIVATE ${CANDELA_TEST_OPT})
  target_compile_definitions(instancing_gl_test PRIVATE CANDELA_INSTANCING_GL=1
                             CANDELA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(instancing_gl_test WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                       DISCOVERY_TIMEOUT 60 PROPERTIES LABELS gl ENVIRONMENT "DISPLAY=")
endif()
