# tests of mesher/octree
