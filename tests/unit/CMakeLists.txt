# unit tests, one subfolder per module
