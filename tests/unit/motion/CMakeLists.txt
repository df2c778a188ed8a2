# unit tests of common/motion
