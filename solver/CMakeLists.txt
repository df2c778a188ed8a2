# stage solver: library + thin executable (filled in by the integration step)
