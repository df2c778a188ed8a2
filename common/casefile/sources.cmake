# sources of common/casefile
