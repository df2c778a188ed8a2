# unit tests of common/casefile
