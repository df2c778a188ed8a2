# command-line tests of the executables
