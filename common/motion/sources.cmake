# sources of common/motion
