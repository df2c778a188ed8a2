# module motion: see common/CMakeLists.txt (cartwheel_module)
# Prescribed motion: roll, canard dither through a rate-limited actuator, pitching, time scales;
# the free roll's time integration.
cartwheel_module(NAME motion
  SOURCES
    actuator.cpp
    canard_motion.cpp
    deflection_profile.cpp
    frames.cpp
    free_roll.cpp
    pitching.cpp
    roll.cpp
    time_scale.cpp
  PUBLIC_LIBS cartwheel::core)
