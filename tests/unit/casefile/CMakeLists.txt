# unit tests of common/casefile
cartwheel_add_test(NAME test_casefile
  SOURCES
    case_text.cpp
    test_case_errors.cpp
    test_case_variants.cpp
    test_free_roll_keys.cpp
    test_load_case.cpp
  LABELS unit
  LIBRARIES cartwheel::casefile)
