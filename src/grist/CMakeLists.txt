# The grist library, one folder per layer (DESIGN.md "Layers").
add_library(grist_lib STATIC
  core/error.cpp
  core/memory_policy.cpp
  core/thread_policy.cpp
  material/material.cpp
  particles/particle_store.cpp
  particles/body_store.cpp
  particles/size_distribution.cpp
  geometry/surface.cpp
  geometry/region.cpp
  geometry/wall.cpp
  geometry/motion.cpp
  geometry/stl_reader.cpp
  geometry/mesh_contact.cpp
  geometry/triangle_tree.cpp
  geometry/rigs.cpp
  neighbor/cell_grid.cpp
  neighbor/neighbor_list.cpp
  contact/model_registry.cpp
  contact/restitution_map.cpp
  contact/parallel_bond.cpp
  integrate/timestep.cpp
  breakage/tavares.cpp
  breakage/ab_t10.cpp
  breakage/incomplete_beta.cpp
  breakage/fragment_sizes.cpp
  breakage/psd.cpp
  breakage/breakage_spec.cpp
  io/csv_reader.cpp
  analysis/bulk_measures.cpp
  analysis/least_squares.cpp
  analysis/rupture_point.cpp
  breakage/fracture_energy_fit.cpp
  breakage/median_energy_fit.cpp
  breakage/t10_fit.cpp
  breakage/compression_tests.cpp
  analysis/surface_profile.cpp
  analysis/repose_angle.cpp
  analysis/drum_surface.cpp
  analysis/contact_force_stats.cpp
  shape/mass_properties.cpp
  shape/union_octree.cpp
  shape/clump_shape.cpp
  shape/mesh_voxels.cpp
  shape/stl_packing.cpp
  shape/random_packing.cpp
  shape/shape_spec.cpp
  shape/bond_layout.cpp
  io/yaml_reader.cpp
  scenario/scenario.cpp
  scenario/bond_spec.cpp
  scenario/contact_model_spec.cpp
  scenario/measure_spec.cpp
  scenario/plausibility.cpp
  shape/particle_template.cpp
  scenario/scenario_digest.cpp
  io/atomic_file.cpp
  io/append_file.cpp
  io/folder_lock.cpp
  io/stop_signals.cpp
  io/process_pool.cpp
  io/folder_bundle.cpp
  io/csv_table.cpp
  io/pvd_writer.cpp
  io/vtk_writer.cpp
  sim/simulation.cpp
  sim/run_estimate.cpp
  sim/force_loops.cpp
  sim/force_kernels_hertz.cpp
  sim/force_kernels_linear.cpp
  sim/force_kernels_hysteretic.cpp
  sim/wall_narrow_phase.cpp
  sim/inserter.cpp
  sim/breakage_process.cpp
  sim/bond_store.cpp
  sim/output_writer.cpp
  sim/run.cpp
  sim/rigid_motion.cpp
  sim/wall_state.cpp
  sim/wall_runtime.cpp
  sim/checkpoint.cpp
  sim/checkpoint_fields.cpp
  sim/scenario_changes.cpp
  sim/stage_runner.cpp
  sim/output_scheduler.cpp
  sim/results_builder.cpp
  sim/run_record.cpp
  measure/measurement_set.cpp
  measure/measurement_factory.cpp
  measure/bulk_measurements.cpp
  measure/discharge.cpp
  measure/restitution.cpp
  measure/sliding_angle.cpp
  measure/force_displacement.cpp
  measure/repose_angle.cpp
  measure/dynamic_repose_angle.cpp
  measure/contact_forces.cpp
  measure/product_size.cpp
  sim/contact_records.cpp
  sim/repeat_summary.cpp
  # calibrate: studies, designs, response surfaces, optimisers and the Bayesian surrogate posterior (issue 13)
  calibrate/batch_measure.cpp
  calibrate/optimise.cpp
  calibrate/gaussian_process.cpp
  calibrate/bayesian.cpp
  calibrate/designs.cpp
  calibrate/response_surface.cpp
  calibrate/objective.cpp
  calibrate/parameter_path.cpp
  calibrate/study_spec.cpp
  calibrate/study_store.cpp
  calibrate/run_executor.cpp
  calibrate/study_runner.cpp
  calibrate/study_analysis.cpp
  calibrate/study_methods.cpp
)
# run.json names the version and the commit at configure time (docs/output.md).
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                OUTPUT_VARIABLE GRIST_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT GRIST_GIT_COMMIT)
  set(GRIST_GIT_COMMIT unknown)
endif()
set_source_files_properties(sim/run_record.cpp PROPERTIES COMPILE_DEFINITIONS
                            "GRIST_VERSION=\"${PROJECT_VERSION}\";GRIST_COMMIT=\"${GRIST_GIT_COMMIT}\"")
target_include_directories(grist_lib PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(grist_lib
  PUBLIC yaml-cpp fmt::fmt nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX
  PRIVATE grist_warnings Eigen3::Eigen NLopt::nlopt_cxx)
target_compile_options(grist_lib PRIVATE ${GRIST_OPT_FLAGS})

# grist calibrate under mpirun (calibrate/mpi_executor.hpp): a library of
# its own, so that only the grist program links libmpi.
if(GRIST_HAVE_MPI)
  add_library(grist_mpi STATIC calibrate/mpi_executor.cpp)
  target_link_libraries(grist_mpi PUBLIC grist_lib MPI::MPI_C PRIVATE grist_warnings)
  target_compile_definitions(grist_mpi PUBLIC GRIST_HAVE_MPI=1
                             PRIVATE OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)  # mpi.h from C++: the C API only
  target_compile_options(grist_mpi PRIVATE ${GRIST_OPT_FLAGS})
endif()
