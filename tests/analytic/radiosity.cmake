# `radiosity` (src/candela/integrators/radiosity.h) rendered: against `path` on the Cornell box
# and a scene of point, spot and directional lights; display modes; the PLY export.
candela_add_test(radiosity_test ${CMAKE_CURRENT_LIST_DIR}/radiosity_test.cpp)
