// GoogleTest main for every cartwheel test binary: traps invalid operations, division by zero
// and overflow so that a NaN or Inf produced anywhere fails the test where it happens.
#include <cfenv>

#include <gtest/gtest.h>

int main(int argc, char** argv) {
    ::testing::InitGoogleTest(&argc, argv);
    feenableexcept(FE_INVALID | FE_DIVBYZERO | FE_OVERFLOW);
    return RUN_ALL_TESTS();
}
