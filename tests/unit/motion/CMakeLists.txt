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
# the free roll's predictor-corrector against exact solutions (order of accuracy, stability)
cartwheel_add_test(NAME test_free_roll SOURCES test_free_roll.cpp LABELS unit verification
                   LIBRARIES cartwheel::motion)
