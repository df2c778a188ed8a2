# unit tests of common/motion
cartwheel_add_test(NAME test_motion
  SOURCES
    test_actuator.cpp
    test_canard_motion.cpp
    test_deflection_profile.cpp
    test_pitching.cpp
    test_roll.cpp
    test_time_scale.cpp
  LABELS unit
  LIBRARIES cartwheel::motion)
