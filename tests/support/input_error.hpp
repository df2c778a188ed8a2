#pragma once
// The one-line reason an InputError gives, for tests of bad input.
#include "common/core/error.hpp"

#include <string>

#include <gtest/gtest.h>

namespace cartwheel::test {

/// Runs `f` and returns the message of the InputError it throws, checking that the message is
/// one line. Fails the test (and returns "") if `f` throws nothing.
template <class F> std::string input_error_of(F&& f) {
    try {
        f();
    } catch (const InputError& e) {
        const std::string message = e.what();
        EXPECT_EQ(message.find('\n'), std::string::npos) << "not one line: " << message;
        return message;
    }
    ADD_FAILURE() << "no InputError thrown";
    return {};
}

} // namespace cartwheel::test
