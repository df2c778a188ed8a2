# mesher/cutcell: exact cut-cell geometry of one cell (docs/mesher.md, step 4). CGAL is
# private: no CGAL type appears in a header of this module.
cartwheel_module(NAME mesher_cutcell
  SOURCES
    predicates.cpp
    clip_2d.cpp
    clip_3d.cpp
    face_builder.cpp
    cut_cell.cpp
    cut_cell_2d.cpp
    cut_cell_3d.cpp
    sub_faces.cpp
  PUBLIC_LIBS cartwheel::common
  PRIVATE_LIBS CGAL::CGAL)
