# unit tests of common/geometry
