# remap: library (operator construction) + thin executable.
add_library(cartwheel_remap STATIC remap_inputs.cpp)
add_library(cartwheel::remap ALIAS cartwheel_remap)
target_include_directories(cartwheel_remap PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(cartwheel_remap PUBLIC cartwheel::common)
cartwheel_target_defaults(cartwheel_remap)

add_executable(remap main.cpp)
target_link_libraries(remap PRIVATE cartwheel::remap CLI11::CLI11)
cartwheel_target_defaults(remap)
