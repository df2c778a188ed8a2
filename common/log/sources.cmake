# sources of common/log
