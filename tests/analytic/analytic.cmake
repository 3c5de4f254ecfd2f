candela_add_test(local_render_test ${CMAKE_CURRENT_LIST_DIR}/local_render_test.cpp)
candela_add_test(whitted_test ${CMAKE_CURRENT_LIST_DIR}/whitted_test.cpp)
