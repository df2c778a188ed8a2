# mesher: library (case geometry, and later the cut-cell mesh builder) + thin executable.
add_library(cartwheel_mesher STATIC
  case_geometry.cpp
  geometry_commands.cpp)
add_library(cartwheel::mesher ALIAS cartwheel_mesher)
target_include_directories(cartwheel_mesher PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(cartwheel_mesher PUBLIC cartwheel::common)
cartwheel_target_defaults(cartwheel_mesher)

add_executable(mesher main.cpp)
target_link_libraries(mesher PRIVATE cartwheel::mesher CLI11::CLI11)
cartwheel_target_defaults(mesher)
