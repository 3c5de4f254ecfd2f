# `photon` and `sppm` (src/candela/integrators/photon.h, sppm.h): density estimates under a point
# light against FORMULAS.md section 8; the Cornell box against `path`; caustic.json's caustic
# against `path`; sppm's convergence on a mirror caustic with a closed form.
candela_add_test(photon_density_test ${CMAKE_CURRENT_LIST_DIR}/photon_density_test.cpp)
candela_add_test(photon_test ${CMAKE_CURRENT_LIST_DIR}/photon_test.cpp
                 ${CMAKE_CURRENT_LIST_DIR}/photon_defaults_test.cpp
                 ${CMAKE_CURRENT_LIST_DIR}/photon_media_test.cpp)
candela_add_test(photon_lpe_test ${CMAKE_CURRENT_LIST_DIR}/photon_lpe_test.cpp)
