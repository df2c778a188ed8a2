# The executables end to end: --help, bad input (one line, non-zero status, no output file),
# and the geometry subcommands.
cartwheel_add_test(NAME test_cli SOURCES test_cli.cpp LABELS unit)
add_dependencies(test_cli mesher remap solver)

# The premeshed pipeline (cases/pipeline.mk) run by make on copies of the coarse cases:
# rebuild rules, a kill mid-run, the threads per job. About a minute on 2 cores.
cartwheel_add_test(NAME test_pipeline SOURCES test_pipeline.cpp LABELS unit TIMEOUT 600
                   LIBRARIES cartwheel::casefile cartwheel::remap)
add_dependencies(test_pipeline mesher remap)
