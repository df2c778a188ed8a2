# sources of common/shapes
