# tests of mesher/surface
