# Unit and verification tests of the solver's pieces (each links cartwheel::solver).
# numerical fluxes (solver/flux) and boundary ghost states (solver/boundary): header-only
cartwheel_add_test(NAME test_flux SOURCES test_flux.cpp test_boundary_states.cpp LABELS unit verification LIBRARIES Eigen3::Eigen)
# the batched (vectorised) van Leer flux the residual's face loops call
cartwheel_add_test(NAME test_van_leer_batch SOURCES test_van_leer_batch.cpp LABELS unit verification LIBRARIES cartwheel::solver)
# Its reference, the inline per-face flux, without fused multiply-adds as the batch is compiled:
# the same operations round alike in any build, -march=native included (which contracts).
set_source_files_properties(test_van_leer_batch.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
# Google Benchmark of it: ns per face, batched against per face (build/benchmarks/bench_van_leer_batch)
if(CARTWHEEL_BENCHMARKS)
  find_package(benchmark CONFIG REQUIRED)
  add_executable(bench_van_leer_batch bench_van_leer_batch.cpp)
  target_link_libraries(bench_van_leer_batch PRIVATE cartwheel::solver benchmark::benchmark)
  cartwheel_target_defaults(bench_van_leer_batch)
  set_target_properties(bench_van_leer_batch PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                        ${PROJECT_BINARY_DIR}/benchmarks)
endif()
# least-squares gradients and limiters (solver/reconstruction)
cartwheel_add_test(NAME test_reconstruction SOURCES test_reconstruction.cpp LABELS unit verification LIBRARIES cartwheel::solver)
# the steady solver against exact solutions (meshes built in memory by the mesher library)
cartwheel_add_test(NAME test_steady SOURCES test_steady.cpp LABELS verification
                   LIBRARIES cartwheel::solver cartwheel::mesher TIMEOUT 900)
cartwheel_add_test(NAME test_steady_cone SOURCES test_steady_cone.cpp LABELS verification
                   LIBRARIES cartwheel::solver cartwheel::mesher TIMEOUT 900)
cartwheel_add_test(NAME test_naca0012 SOURCES test_naca0012.cpp LABELS validation
                   LIBRARIES cartwheel::solver cartwheel::mesher TIMEOUT 1200)
# the solver's VTK output (solver/output/vtk_solution, vtk_series), read back with VTK's readers
cartwheel_add_test(NAME test_vtk_solution SOURCES test_vtk_solution.cpp LABELS unit LIBRARIES cartwheel::solver cartwheel::mesher ${VTK_LIBRARIES})
cartwheel_add_test(NAME test_multigrid SOURCES test_multigrid.cpp LABELS verification
                   LIBRARIES cartwheel::solver cartwheel::mesher TIMEOUT 900)
# small cut cells merged into neighbours (solver/mesh/small_cell_merging)
cartwheel_add_test(NAME test_small_cell_merging SOURCES test_small_cell_merging.cpp LABELS unit verification
                   LIBRARIES cartwheel::solver cartwheel::mesher)
# the residual's cell blocks (solver/discretization/cell_blocks)
cartwheel_add_test(NAME test_cell_blocks SOURCES test_cell_blocks.cpp LABELS unit
                   LIBRARIES cartwheel::solver cartwheel::mesher)
# solution-adaptive refinement: the marks file, the vorticity sensor, the mesher refining marks
cartwheel_add_test(NAME test_adaptation SOURCES test_adaptation.cpp LABELS unit verification
                   LIBRARIES cartwheel::solver cartwheel::mesher)
# the dual-time solver: BDF terms, the geometric conservation law of moving domains, temporal
# order on a convected vortex, restarts (solver/unsteady, solver/motion)
cartwheel_add_test(NAME test_unsteady SOURCES test_unsteady.cpp LABELS verification
                   LIBRARIES cartwheel::solver cartwheel::mesher TIMEOUT 900)
# the dual-time solver with a free roll: the heavy limit, a canted-fin spin-up (sign, units),
# resuming bitwise (solver/unsteady/free_roll_coupling)
cartwheel_add_test(NAME test_free_roll_solver SOURCES test_free_roll_solver.cpp LABELS verification
                   LIBRARIES cartwheel::solver cartwheel::mesher TIMEOUT 900)
cartwheel_add_test(NAME test_remapped_states SOURCES test_remapped_states.cpp LABELS unit
                   LIBRARIES cartwheel::solver cartwheel::mesher cartwheel::remap)
