# The executables end to end: --help, bad input (one line, non-zero status, no output file),
# and the geometry subcommands.
cartwheel_add_test(NAME test_cli SOURCES test_cli.cpp LABELS unit)
add_dependencies(test_cli mesher remap solver)

# What the pipeline tests share (make on a copy of a case, the plan, the conservation check).
add_library(cartwheel_pipeline_harness STATIC pipeline_harness.cpp)
target_link_libraries(cartwheel_pipeline_harness PUBLIC cartwheel_test_support cartwheel::remap)
cartwheel_target_defaults(cartwheel_pipeline_harness)

# The premeshed pipeline (cases/pipeline.mk) run by make on copies of the coarse cases:
# rebuild rules, a kill mid-run, the threads per job, conservation of every operator (RM-1
# coarse and AGARD CT5). A few minutes on 2 cores.
cartwheel_add_test(NAME test_pipeline SOURCES test_pipeline.cpp
                   LABELS unit TIMEOUT 900 LIBRARIES cartwheel::casefile cartwheel_pipeline_harness)
add_dependencies(test_pipeline mesher remap)

# The same at full size: RM-1, schedule 1, 1-deg steps, one revolution (about 1M cells a mesh;
# some 20 minutes on 2 cores).
cartwheel_add_test(NAME test_pipeline_revolution
                   SOURCES test_pipeline_revolution.cpp
                   LABELS slow TIMEOUT 5400 LIBRARIES cartwheel::casefile cartwheel_pipeline_harness)
add_dependencies(test_pipeline_revolution mesher remap)

# The premeshed pipeline run to its end (plan, meshes, operators, the dual-time solve) on the
# coarse RM-1 dither case, three revolutions; then bad premeshed input. About 4 min on 2 cores.
cartwheel_add_test(NAME test_pipeline_solve SOURCES test_pipeline_solve.cpp
                   LABELS unit TIMEOUT 1800 LIBRARIES cartwheel_pipeline_harness)
add_dependencies(test_pipeline_solve mesher remap solver)

# The mesher on geometries whose surface union needs the rounding repair (issue 23).
cartwheel_add_test(NAME test_cli_union SOURCES test_cli_union.cpp LABELS unit)
add_dependencies(test_cli_union mesher)
