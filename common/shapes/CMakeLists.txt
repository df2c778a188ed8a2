# module shapes: see common/CMakeLists.txt (cartwheel_module)
cartwheel_module(NAME shapes
  SOURCES
    mesh_builder.cpp
    sphere.cpp
    revolution.cpp
    fins.cpp
    missile.cpp
    airfoils.cpp
    transform.cpp
    recipe.cpp
    recipe_parse.cpp
  PUBLIC_LIBS cartwheel::core)
