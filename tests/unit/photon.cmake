# Photon mapping's parts (src/candela/photon/): the kd-tree against brute force, emission
# sampling's flux per light type, photon tracing's power bookkeeping.
candela_add_test(photon_map_test ${CMAKE_CURRENT_LIST_DIR}/photon_map_test.cpp)
candela_add_test(photon_emission_test ${CMAKE_CURRENT_LIST_DIR}/photon_emission_test.cpp)
