# `radiosity` (src/candela/integrators/radiosity.h) rendered: against `path` on the Cornell box
# and a scene of point, spot and directional lights; display modes; the PLY export. Issue 18:
# its default settings against Tungsten's render of Bitterli's Cornell box; the energy books
# balance with every form-factor method; the matrix is reciprocal.
candela_add_test(radiosity_test ${CMAKE_CURRENT_LIST_DIR}/radiosity_test.cpp
                 ${CMAKE_CURRENT_LIST_DIR}/radiosity_defaults_test.cpp
                 ${CMAKE_CURRENT_LIST_DIR}/radiosity_energy_test.cpp)
