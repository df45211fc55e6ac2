find_package(GTest REQUIRED)

# One executable per test file; each registered explicitly with its label.
function(grist_test name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE grist_lib GTest::gtest GTest::gtest_main grist_warnings)
  target_compile_options(${name} PRIVATE ${GRIST_OPT_FLAGS})
  add_test(NAME ${name} COMMAND ${name})
  # Passive waiting: threads that sleep at barriers instead of spinning, so
  # tests running side by side (ctest -j) do not starve each other.
  set_tests_properties(${name} PROPERTIES LABELS ${label} ENVIRONMENT OMP_WAIT_POLICY=passive)
endfunction()

grist_test(test_size_distribution unit unit/test_size_distribution.cpp)
grist_test(test_walls unit unit/test_walls.cpp)
grist_test(test_share_of_groups unit unit/test_share_of_groups.cpp)
grist_test(test_io unit unit/test_io.cpp)
grist_test(test_restitution_map unit unit/test_restitution_map.cpp)
grist_test(test_scenario_errors unit unit/test_scenario_errors.cpp)
grist_test(test_normal_impact verification verification/test_normal_impact.cpp)
grist_test(test_rolling_resistance verification verification/test_rolling_resistance.cpp)
grist_test(test_adhesion verification verification/test_adhesion.cpp)
grist_test(test_heap_at_rest verification verification/test_heap_at_rest.cpp)
grist_test(test_example_moist_beads verification verification/test_example_moist_beads.cpp)
target_compile_definitions(test_example_moist_beads PRIVATE GRIST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
grist_test(test_example_rigs verification verification/test_example_rigs.cpp)
target_compile_definitions(test_example_rigs PRIVATE GRIST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
grist_test(test_restitution verification verification/test_restitution.cpp)
grist_test(test_energy_conservation verification verification/test_energy_conservation.cpp)
grist_test(test_settle_demo verification verification/test_settle_demo.cpp)
target_compile_definitions(test_settle_demo PRIVATE GRIST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
grist_test(test_friction verification verification/test_friction.cpp)
grist_test(test_golden_trajectory regression regression/test_golden_trajectory.cpp)
target_compile_definitions(test_golden_trajectory PRIVATE GRIST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
grist_test(test_determinism verification verification/test_determinism.cpp)
grist_test(test_least_squares unit unit/test_least_squares.cpp)
grist_test(test_fracture_energy_fit verification unit/test_fracture_energy_fit.cpp)
grist_test(test_fit_interval_coverage verification verification/test_fit_interval_coverage.cpp)
grist_test(test_median_energy_fit verification unit/test_median_energy_fit.cpp)
grist_test(test_t10_fit unit unit/test_t10_fit.cpp)
add_test(NAME cli_bad_input COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad_input.sh $<TARGET_FILE:grist>)
set_tests_properties(cli_bad_input PROPERTIES LABELS unit)
grist_test(test_neighbor_list unit unit/test_neighbor_list.cpp)
grist_test(test_run_guards unit unit/test_run_guards.cpp)
grist_test(test_thread_policy unit unit/test_thread_policy.cpp)
grist_test(test_rigid_rotation unit unit/test_rigid_rotation.cpp)
grist_test(test_plausibility unit unit/test_plausibility.cpp)
grist_test(test_stage_until unit unit/test_stage_until.cpp)
grist_test(test_phase_timer unit unit/test_phase_timer.cpp)
grist_test(test_study_runner unit unit/test_study_runner.cpp)
target_compile_definitions(test_study_runner PRIVATE GRIST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
grist_test(test_tavares verification verification/test_tavares.cpp)
grist_test(test_ab_t10 unit unit/test_ab_t10.cpp)
grist_test(test_fragment_sizes verification verification/test_fragment_sizes.cpp)
grist_test(test_psd unit unit/test_psd.cpp)
grist_test(test_breakage_errors unit unit/test_breakage_errors.cpp)
grist_test(test_breakage_replacement verification verification/test_breakage_replacement.cpp)
set_tests_properties(test_breakage_replacement PROPERTIES ENVIRONMENT OMP_WAIT_POLICY=passive)
grist_test(test_example_corn_drop_weight verification verification/test_example_corn_drop_weight.cpp)
target_compile_definitions(test_example_corn_drop_weight PRIVATE GRIST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
grist_test(test_example_rice_compression_breakage verification verification/test_example_rice_compression_breakage.cpp)
target_compile_definitions(test_example_rice_compression_breakage PRIVATE GRIST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Every example scenario must pass validation (`grist check` exits 0). The
# list is explicit; example_list_complete fails when examples/ holds a
# scenario that is not in it (or the list names one that is gone).
set(GRIST_EXAMPLES drum_spheres funnel_flow moist_beads_adhesion rice_hopper_fill rig_lifted_cylinder rig_measuring_cylinder
                   rig_piston_press rig_rotating_drum rig_tilting_plate rig_wedge_hopper settle_demo
                   wheat_measuring_cylinder rice_hopper_fill_quick beverloo_bin
                   rice_drum corn_drum corn_bulk_density rice_restitution_drop corn_tilting_plate
                   rice_compression rice_lifted_cylinder rice_lifted_cylinder_full_tube rice_wedge_hopper rice_wedge_hopper_5000 corn_drop_weight bonded_maize_kernel
                   rice_compression_breakage bonded_wheat_kernel maize_impact_cutting wheat_impact_cutting
                   barley_impact_cutting)
foreach(example ${GRIST_EXAMPLES})
  add_test(NAME example_check_${example}
           COMMAND grist check ${PROJECT_SOURCE_DIR}/examples/${example}.yaml)
  set_tests_properties(example_check_${example} PROPERTIES LABELS unit)
endforeach()
string(REPLACE ";" " " GRIST_EXAMPLES_TEXT "${GRIST_EXAMPLES}")
add_test(NAME example_list_complete
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/examples_listed.sh ${PROJECT_SOURCE_DIR}/examples
                 "${GRIST_EXAMPLES_TEXT}")
set_tests_properties(example_list_complete PROPERTIES LABELS unit)
grist_test(test_bulk_measures unit unit/test_bulk_measures.cpp)
grist_test(test_contact_kernel unit unit/test_contact_kernel.cpp)
grist_test(test_hertz_lanes unit unit/test_hertz_lanes.cpp)
grist_test(test_rigid_bodies verification verification/test_rigid_bodies.cpp)
grist_test(test_motion unit unit/test_motion.cpp)
grist_test(test_mesh_contact unit unit/test_mesh_contact.cpp)
grist_test(test_mass_properties unit unit/test_mass_properties.cpp)
grist_test(test_clump_shapes unit unit/test_clump_shapes.cpp)
grist_test(test_random_packing unit unit/test_random_packing.cpp)
grist_test(test_checkpoint_restart verification verification/test_checkpoint_restart.cpp)
grist_test(test_mesh_walls verification verification/test_mesh_walls.cpp)
grist_test(test_piston_hertz verification verification/test_piston_hertz.cpp)
grist_test(test_drum_energy verification verification/test_drum_energy.cpp)
grist_test(test_driven_piston verification verification/test_driven_piston.cpp)
grist_test(test_wall_drag unit unit/test_wall_drag.cpp)
grist_test(test_rigs unit unit/test_rigs.cpp)
grist_test(test_fuzz_corpus unit unit/test_fuzz_corpus.cpp)
target_compile_definitions(test_fuzz_corpus PRIVATE GRIST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
grist_test(test_checkpoint_fuzz_corpus unit unit/test_checkpoint_fuzz_corpus.cpp)
target_compile_definitions(test_checkpoint_fuzz_corpus PRIVATE GRIST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(test_checkpoint_fuzz_corpus PRIVATE ${PROJECT_SOURCE_DIR}/fuzz)

add_test(NAME cli_interrupt_resume COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/interrupt_resume.sh $<TARGET_FILE:grist>)
set_tests_properties(cli_interrupt_resume PROPERTIES LABELS verification)
add_test(NAME cli_models_table COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/models_table.sh $<TARGET_FILE:grist>)
set_tests_properties(cli_models_table PROPERTIES LABELS unit)
add_test(NAME cli_rice_grain_mass COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/rice_grain_mass.sh $<TARGET_FILE:grist>)
set_tests_properties(cli_rice_grain_mass PROPERTIES LABELS verification)

grist_test(test_tangential_vibration verification verification/test_tangential_vibration.cpp)
grist_test(test_sphere_sphere_rolling verification verification/test_sphere_sphere_rolling.cpp)
grist_test(test_oblique_impact verification verification/test_oblique_impact.cpp)
grist_test(test_domain_removal verification verification/test_domain_removal.cpp)
grist_test(test_bulk_density verification verification/test_bulk_density.cpp)
grist_test(test_mass_rate_insertion verification verification/test_mass_rate_insertion.cpp)
grist_test(test_example_tilting_plate verification verification/test_example_tilting_plate.cpp)
target_compile_definitions(test_example_tilting_plate PRIVATE GRIST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The user documentation cites the grain papers by name and links only to
# files (and headings) inside the repository; the second test shows the
# check reports each kind of defect it looks for.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME docs_check COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_docs.py ${PROJECT_SOURCE_DIR})
set_tests_properties(docs_check PROPERTIES LABELS unit)
add_test(NAME docs_check_selftest
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/docs/test_check_docs.py ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_docs.py)
set_tests_properties(docs_check_selftest PROPERTIES LABELS unit)
grist_test(test_resume_extend verification verification/test_resume_extend.cpp)
add_test(NAME cli_output_folder COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/output_folder.sh $<TARGET_FILE:grist>)
set_tests_properties(cli_output_folder PROPERTIES LABELS verification)
add_test(NAME cli_proc_bind_threads COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/proc_bind_threads.sh $<TARGET_FILE:grist>)
set_tests_properties(cli_proc_bind_threads PROPERTIES LABELS unit SKIP_RETURN_CODE 77)
grist_test(test_scenario_digest unit unit/test_scenario_digest.cpp)
grist_test(test_repose_angle verification verification/test_repose_angle.cpp)
grist_test(test_drum_surface verification verification/test_drum_surface.cpp)
grist_test(test_contact_force_stats unit unit/test_contact_force_stats.cpp)
grist_test(test_random unit unit/test_random.cpp)
grist_test(test_repeat_summary unit unit/test_repeat_summary.cpp)
grist_test(test_calibrate_math unit unit/test_calibrate_math.cpp)
grist_test(test_folder_bundle unit unit/test_folder_bundle.cpp)
add_test(NAME cli_calibrate COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/calibrate.sh $<TARGET_FILE:grist>
                                    ${PROJECT_SOURCE_DIR}/examples/studies)
set_tests_properties(cli_calibrate PROPERTIES LABELS verification)
add_test(NAME cli_calibrate_mpi COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/calibrate_mpi.sh $<TARGET_FILE:grist>
                                        ${PROJECT_SOURCE_DIR}/examples/studies ${GRIST_HAVE_MPI})
set_tests_properties(cli_calibrate_mpi PROPERTIES LABELS verification SKIP_RETURN_CODE 77)
add_test(NAME cli_repeat COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/repeat.sh $<TARGET_FILE:grist>)
set_tests_properties(cli_repeat PROPERTIES LABELS regression)

# grist plot: the Python package against synthetic folders (unit), the
# subcommand and output.plots on a real short run. Both use the interpreter
# grist plot uses (GRIST_PLOT_PYTHON, apps/grist/CMakeLists.txt).
add_test(NAME python_grist_plot
         COMMAND ${GRIST_PLOT_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_grist_plot.py)
set_tests_properties(python_grist_plot PROPERTIES LABELS unit
                     ENVIRONMENT "PYTHONPATH=${PROJECT_SOURCE_DIR}/python;MPLBACKEND=Agg")
add_test(NAME python_grist_plot_study
         COMMAND ${GRIST_PLOT_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_grist_plot_study.py)
set_tests_properties(python_grist_plot_study PROPERTIES LABELS unit
                     ENVIRONMENT "PYTHONPATH=${PROJECT_SOURCE_DIR}/python;MPLBACKEND=Agg")
add_test(NAME python_hopper_sweep_figure
         COMMAND ${GRIST_PLOT_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_hopper_sweep_figure.py)
set_tests_properties(python_hopper_sweep_figure PROPERTIES LABELS unit ENVIRONMENT "MPLBACKEND=Agg")
add_test(NAME cli_calibrate_plot COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/calibrate_plot.sh $<TARGET_FILE:grist>
                                         ${PROJECT_SOURCE_DIR}/examples/studies)
set_tests_properties(cli_calibrate_plot PROPERTIES LABELS unit)
add_test(NAME lab_examples COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/lab_examples.sh $<TARGET_FILE:grist>
                                   ${PROJECT_SOURCE_DIR}/examples)
set_tests_properties(lab_examples PROPERTIES LABELS verification)
add_test(NAME cli_plot COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/plot.sh $<TARGET_FILE:grist>)
set_tests_properties(cli_plot PROPERTIES LABELS unit)
add_test(NAME cli_fit COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/fit.sh $<TARGET_FILE:grist> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_fit PROPERTIES LABELS unit)

# Beverloo's law for a flat-bottomed bin (issue 11, item 5): the three
# orifices in CI (80 s on one core, 2026-12-18).
add_executable(test_beverloo_discharge verification/test_beverloo_discharge.cpp)
target_link_libraries(test_beverloo_discharge PRIVATE grist_lib GTest::gtest GTest::gtest_main grist_warnings)
target_compile_options(test_beverloo_discharge PRIVATE ${GRIST_OPT_FLAGS})
add_test(NAME test_beverloo_discharge COMMAND test_beverloo_discharge)
set_tests_properties(test_beverloo_discharge PROPERTIES LABELS verification ENVIRONMENT OMP_WAIT_POLICY=passive)

# Heap angle against rolling and sliding friction (issue 11, item 6): every
# friction over three seeds (about 100 s on one core).
add_executable(test_heap_friction_trend verification/test_heap_friction_trend.cpp)
target_link_libraries(test_heap_friction_trend PRIVATE grist_lib GTest::gtest GTest::gtest_main grist_warnings)
target_compile_options(test_heap_friction_trend PRIVATE ${GRIST_OPT_FLAGS})
add_test(NAME test_heap_friction_trend COMMAND test_heap_friction_trend)
set_tests_properties(test_heap_friction_trend PROPERTIES LABELS verification ENVIRONMENT OMP_WAIT_POLICY=passive)

# Two targets, two frictions (issue 13): the wedge-hopper study recovers the
# frictions of its synthetic lab values (docs/calibrate.md); 22 runs, about
# 2.5 min on one core.
add_test(NAME calibration_two_friction_study COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/two_friction_study.sh
                                             $<TARGET_FILE:grist> ${PROJECT_SOURCE_DIR}/examples/studies)
set_tests_properties(calibration_two_friction_study PROPERTIES LABELS calibration TIMEOUT 1200)
add_test(NAME calibration_one_target_bayesian COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/one_target_bayesian.sh
         $<TARGET_FILE:grist> ${PROJECT_SOURCE_DIR}/examples/studies)
set_tests_properties(calibration_one_target_bayesian PROPERTIES LABELS calibration TIMEOUT 1200)
# One friction from a heap angle (issue 13, acceptance 2): BOBYQA recovers
# the static friction 0.40 +/- 0.03 of a 6,000-bead heap from its angle in at
# most 30 runs (docs/calibrate.md); about a minute a run on one core.
add_test(NAME calibration_sphere_heap_optimise COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/sphere_heap_optimise.sh
         $<TARGET_FILE:grist> ${PROJECT_SOURCE_DIR}/examples/studies)
set_tests_properties(calibration_sphere_heap_optimise PROPERTIES LABELS calibration TIMEOUT 2700)
# The measurements (issue 11) against closed forms, restarts and bad input.
grist_test(test_sliding_angle verification verification/test_sliding_angle.cpp)
grist_test(test_restitution_drop verification verification/test_restitution_drop.cpp)
grist_test(test_force_displacement verification verification/test_force_displacement.cpp)
grist_test(test_discharge unit unit/test_discharge.cpp)
grist_test(test_measure_errors unit unit/test_measure_errors.cpp)
grist_test(test_measure_restart verification verification/test_measure_restart.cpp)
grist_test(test_measure_null_reasons verification verification/test_measure_null_reasons.cpp)
# Bonded-sphere grains (seed 002; issue 12 verification item 3).
grist_test(test_bonds verification verification/test_bonds.cpp)
grist_test(test_parallel_bond unit unit/test_parallel_bond.cpp)
# Calibration methods as a library (issue 13): optimisers, the GP surrogate,
# the Bayesian posterior, all against closed-form "simulators".
grist_test(test_optimise unit unit/test_optimise.cpp)
grist_test(test_gaussian_process unit unit/test_gaussian_process.cpp)
grist_test(test_bayesian unit unit/test_bayesian.cpp)
grist_test(test_contact_forces_column verification verification/test_contact_forces_column.cpp)
grist_test(test_dynamic_repose_recorder verification verification/test_dynamic_repose_recorder.cpp)
