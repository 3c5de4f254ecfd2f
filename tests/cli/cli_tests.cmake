foreach(case unknown_integrator unknown_integrator_in_file missing_scene malformed_json unknown_key
        scene_not_a_file huge_string_value deep_nesting
        non_finite_number negative_radius bad_cutoff unknown_material missing_mesh_file
        empty_scene wrong_length bad_output_format bad_setting settings_in_file_checked info
        threads_identical sigint_writes_partial_image path_interrupt_resume_identical
        path_time_budget resume_bad_checkpoint compare_reports_and_exits
        compare_lpe_reports_per_expression compare_against_two_scenes compare_reference photon_and_sppm
        gl_render_headless gl_too_many_lights gl_spot_exponent_beyond_opengl gl_no_context
        sigint_stops_photon_tracing sigint_stops_loading time_budget_stops_photon_tracing checkpoint_damaged_refused
        resume_hint_is_a_command image_write_failure_rescued radiosity_export_failure_keeps_image
        output_is_not_an_input compare_bad_lists_and_outputs accel_choices_and_heatmap)
  add_test(NAME cli.${case}
           COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/cli_test.sh $<TARGET_FILE:candela_cli> ${case})
  set_tests_properties(cli.${case} PROPERTIES LABELS cli TIMEOUT 60)
endforeach()

# The viewer under a virtual X server (xvfb-run, package xvfb + xauth: scripts/setup.sh). One at
# a time: parallel `xvfb-run -a` can race for the same display number.
find_program(XVFB_RUN xvfb-run REQUIRED)
foreach(case screenshot_matches_gl orbit_light_moves_the_lit_spot cpu_render_matches_local
        no_display bad_orbit_light)
  add_test(NAME view.${case}
           COMMAND ${XVFB_RUN} -a bash ${CMAKE_CURRENT_LIST_DIR}/view_test.sh
                   $<TARGET_FILE:candela_cli> ${case})
  set_tests_properties(view.${case} PROPERTIES LABELS "gl;viewer" TIMEOUT 120 RESOURCE_LOCK xvfb)
endforeach()

# Issue 17, the renderer's side (tests/cli/robust_test.sh): memory refused before allocating,
# finite images from hostile values.
foreach(case memory_photon memory_sppm memory_radiosity_patches memory_radiosity_patch_area
        memory_radiosity_matrix memory_radiosity_links memory_film memory_dipole huge_emissive_sphere point_light_overflow
        photon_power_overflow radiosity_analytic_full untraceable_rays mutant_reproducers)
  add_test(NAME cli.robust.${case}
           COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/robust_test.sh $<TARGET_FILE:candela_cli> ${case})
  set_tests_properties(cli.robust.${case} PROPERTIES LABELS cli TIMEOUT 60)
endforeach()

# compare's contact sheet (tests/cli/compare_sheet_test.sh): its size from the layout rules, each
# integrator's tile equal to the PNG `candela render` writes, one sheet per --lpe expression.
foreach(case tiles_are_the_renders lpe_sheets_and_write_failure)
  add_test(NAME cli.compare_sheet.${case}
           COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/compare_sheet_test.sh $<TARGET_FILE:candela_cli>
                   ${case})
  set_tests_properties(cli.compare_sheet.${case} PROPERTIES LABELS cli TIMEOUT 60)
endforeach()
