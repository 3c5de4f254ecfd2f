# Importance sampling tables (core/distribution.h) and the Monte Carlo light sampler
# (lights/light_sampler.h).
candela_add_test(distribution_test ${CMAKE_CURRENT_LIST_DIR}/distribution_test.cpp)
candela_add_test(light_sampler_test ${CMAKE_CURRENT_LIST_DIR}/light_sampler_test.cpp)
