# The integrators' closed-form and agreement tests again with each of candela's own acceleration
# structures (render.accel, set through the environment variable CANDELA_ACCEL;
# docs/ACCELERATION.md): every integrator renders through the same Accel queries, so each
# structure must give the same closed forms. The small, fast tests of each integrator, one
# process per executable; label accel_matrix (the Release ctest; not the sanitizer run, which
# runs the structures themselves in AccelStructures.*).
set(candela_accel_matrix
  "local_render_test:LocalRender.*"
  "whitted_test:WhittedClosedForms.*:WhittedAgreement.*:WhittedRayTree.*"
  "path_test:PathFurnace.*:PathClosedSphere.*:PathPointLightInSphere.*:PathParallelPlates.*:PathAgreement.*"
  "photon_test:PhotonDirectVisualisation.*:SppmConvergence.*"
  "sppm_accuracy_test:SppmStandardError.CoversTheErrorInALitSphere:SppmMediaVacuum.*:SppmMediaVisibility.*"
  "radiosity_test:RadiosityDisplay.*:RadiosityLights.PointSpotAndDirectionalLightsAgreeWithPath"
  "instancing_test:Instancing.RendersAsTheCopies*:Instancing.HitsEqualTheFlattenedScene")
foreach(accel bvh kdtree grid)
  foreach(entry ${candela_accel_matrix})
    string(FIND "${entry}" ":" colon)
    string(SUBSTRING "${entry}" 0 ${colon} exe)
    math(EXPR start "${colon} + 1")
    string(SUBSTRING "${entry}" ${start} -1 filter)
    string(REPLACE "_test" "" area ${exe})
    add_test(NAME accel_matrix.${accel}.${area} COMMAND ${exe} --gtest_filter=${filter}
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(accel_matrix.${accel}.${area} PROPERTIES
                         ENVIRONMENT CANDELA_ACCEL=${accel} LABELS accel_matrix)
  endforeach()
endforeach()
