# solver: library (flow solver) + thin executable.
add_library(cartwheel_solver STATIC solver_inputs.cpp)
add_library(cartwheel::solver ALIAS cartwheel_solver)
target_include_directories(cartwheel_solver PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(cartwheel_solver PUBLIC cartwheel::common)
cartwheel_target_defaults(cartwheel_solver)

add_executable(solver main.cpp)
target_link_libraries(solver PRIVATE cartwheel::solver CLI11::CLI11)
cartwheel_target_defaults(solver)
