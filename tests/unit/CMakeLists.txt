# Unit tests, one subfolder per module (each links the module it tests).
add_subdirectory(core)
add_subdirectory(geometry)
add_subdirectory(shapes)
add_subdirectory(motion)
add_subdirectory(casefile)
add_subdirectory(mesher)
add_subdirectory(solver)
add_subdirectory(remap)
