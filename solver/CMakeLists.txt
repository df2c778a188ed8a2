# solver: the flow solver library (cartwheel::solver) and the thin executable.
#   physics/          the perfect gas, states, non-dimensionalisation
#   flux/             numerical fluxes (van Leer ALE splitting, HLLC)
#   boundary/         ghost states: slip walls, far field, symmetry planes
#   mesh/             the solver's view of a mesh level, built from the mesher's output
#   motion/           how the faces move: swept volume rates of rigid rotations (ALE)
#   reconstruction/   least-squares gradients and limiters
#   discretization/   the residual (flux balance) of a level
#   multigrid/        Runge-Kutta smoother, FAS cycles
#   loads/            forces and moments on the walls
#   output/           forces.csv, history, VTK, restart files
#   adaptation/       refinement sensor and the marks it writes for the mesher
#   session/          what a solve on one mesh sets up: flow levels, multigrid, loads
#   steady/           the steady driver; the sequential-static problem of an unsteady case
#   unsteady/         the dual-time driver: BDF terms, the case's motion per time level
cartwheel_stage(NAME solver
  SOURCES
    solver_inputs.cpp
    adaptation/refine_sensor.cpp
    mesh/flow_levels.cpp
    mesh/small_cell_merging.cpp
    motion/face_motion.cpp
    reconstruction/least_squares.cpp
    reconstruction/limiters.cpp
    flux/van_leer_batch.cpp
    discretization/cell_blocks.cpp
    discretization/level_residual.cpp
    multigrid/multigrid.cpp
    loads/loads.cpp
    output/csv_table.cpp
    output/restart.cpp
    output/vtk_series.cpp
    output/vtk_solution.cpp
    session/flow_session.cpp
    session/pseudo_time_iteration.cpp
    settings.cpp
    steady/sequential_static.cpp
    steady/steady_solver.cpp
    unsteady/case_motion.cpp
    unsteady/dual_time_tables.cpp
    unsteady/free_roll_coupling.cpp
    unsteady/mesh_stream.cpp
    unsteady/periodicity.cpp
    unsteady/premeshed_plan.cpp
    unsteady/remapped_states.cpp
    unsteady/unsteady_solver.cpp
  LIBS cartwheel::remap)
# std::sqrt without the errno check GCC otherwise emits around every sqrtsd (a compare and a
# branch to libm for negative inputs; nothing reads errno from maths). The NACA 0012 M 0.8
# solve on 1 thread, 5 alternated runs: medians 3.375 s -> 3.215 s (5%), identical results.
target_compile_options(cartwheel_solver PRIVATE -fno-math-errno)
# The batched van Leer flux is compiled once per instruction set (target_clones); without
# fused multiply-adds every copy rounds alike, so results do not depend on the processor.
# -fno-trapping-math lets GCC turn the selection between the regimes into blends: without it
# only the AVX-512 copy (masked operations) vectorises, and the AVX2 and baseline copies run
# one face at a time with a branch per regime (GCC 12: "control flow in loop"). The loop
# computes every operation of both regimes anyway, so no trap is added or removed.
set_source_files_properties(flux/van_leer_batch.cpp PROPERTIES COMPILE_OPTIONS
                            "-ffp-contract=off;-fno-trapping-math")
