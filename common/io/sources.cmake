# sources of common/io
