# The executables end to end: --help, bad input (one line, non-zero status, no output file),
# and the geometry subcommands.
cartwheel_add_test(NAME test_cli SOURCES test_cli.cpp LABELS unit)
add_dependencies(test_cli mesher remap solver)
