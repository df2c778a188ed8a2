# unit tests of common/core
