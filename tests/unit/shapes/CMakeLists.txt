# unit tests of common/shapes
