# `sppm` (src/candela/integrators/sppm.h): its standard error against the actual error (10
# seeds, a closed form without smoothing bias); its defaults against Tungsten's Cornell box.
candela_add_test(sppm_standard_error_test ${CMAKE_CURRENT_LIST_DIR}/sppm_standard_error_test.cpp)
candela_add_test(sppm_defaults_test ${CMAKE_CURRENT_LIST_DIR}/sppm_defaults_test.cpp)
