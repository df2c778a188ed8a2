# tests of mesher/cutcell
