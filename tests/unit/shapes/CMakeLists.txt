# unit tests of common/shapes
cartwheel_add_test(NAME test_shapes
  SOURCES test_solids.cpp test_fins.cpp test_missile.cpp test_airfoils.cpp test_recipes.cpp
  LABELS unit
  LIBRARIES cartwheel::shapes cartwheel::geometry)
