# `radiosity` (src/candela/radiosity/): meshing and point location, direct light, form factors
# against FORMULAS.md section 3, the solvers against section 4.
candela_add_test(radiosity_unit_test
  ${CMAKE_CURRENT_LIST_DIR}/radiosity_mesh_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/radiosity_form_factor_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/radiosity_solver_test.cpp
  # Issue 17: memory estimates, untraceable rays, finite photon power, solvable systems.
  ${CMAKE_CURRENT_LIST_DIR}/robustness_test.cpp)
