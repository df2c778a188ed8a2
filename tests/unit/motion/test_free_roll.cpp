// FreeRollIntegrator (common/motion/free_roll.hpp): the predictor-corrector pair of the free
// roll against exact solutions: exact for a constant moment, second order on linear roll
// damping (the rate, the angle, and the predicted motion a loosely coupled flow step sees),
// its stability limit, and a resumed integrator continuing bit for bit.
#include "common/motion/free_roll.hpp"
#include "tests/support/validation_table.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

namespace cartwheel {
namespace {

test::ValidationTable& table() {
    static test::ValidationTable rows("test_free_roll");
    return rows;
}

TEST(FreeRoll, NoMomentKeepsTheRateExactlyAndTheAngleLinear) {
    FreeRollIntegrator roll(FreeRollLevel{0.0, 10.0, 3.5, 0.0});
    for (int n = 1; n <= 100; ++n) {
        const FreeRollLevel p = roll.predict(0.01);
        EXPECT_EQ(p.rate, 3.5);
        roll.correct(p.time, 0.0);
        EXPECT_EQ(roll.now().rate, 3.5);
    }
    EXPECT_NEAR(roll.now().phi, 10.0 + 3.5 * 1.0, 1e-12);
}

TEST(FreeRoll, AConstantMomentIsIntegratedExactly) {
    // p = p0 + a t is linear and phi = phi0 + p0 t + a t^2 / 2 quadratic: the trapezoidal rule
    // is exact for both, whatever the step (here uneven).
    const double a = -2.5, p0 = 1.5, phi0 = -0.3;
    FreeRollIntegrator roll(FreeRollLevel{0.0, phi0, p0, a});
    double t = 0.0;
    for (double dt : {0.1, 0.05, 0.2, 0.3, 0.01, 0.15}) {
        const FreeRollLevel p = roll.predict(dt);
        t += dt;
        // The predictor is exact too: the acceleration it extrapolates is constant.
        EXPECT_NEAR(p.rate, p0 + a * t, 1e-14);
        roll.correct(t, a);
        EXPECT_NEAR(roll.now().rate, p0 + a * t, 1e-14);
        EXPECT_NEAR(roll.now().phi, phi0 + p0 * t + 0.5 * a * t * t, 1e-14);
    }
}

/// Linear roll damping, dp/dt = A - B p: p(t) = p_eq + (p0 - p_eq) exp(-B t), p_eq = A / B,
/// and phi(t) = phi0 + p_eq t + (p0 - p_eq) (1 - exp(-B t)) / B. As in the solver, the
/// acceleration of a step is that of the motion the step was solved with (the predicted
/// rate), and the integrator is corrected with it. Over two time constants, `steps` steps:
/// the largest errors of the corrected rate and angle and of the predicted rate.
struct DampingErrors {
    double rate = 0.0, phi = 0.0, predicted_rate = 0.0;
};
DampingErrors damping_errors(int steps) {
    const double A = 3.0, B = 2.0, p0 = -1.0, phi0 = 0.5;
    const double p_eq = A / B, t_end = 2.0 / B, dt = t_end / steps;
    auto exact_rate = [&](double t) { return p_eq + (p0 - p_eq) * std::exp(-B * t); };
    auto exact_phi = [&](double t) {
        return phi0 + p_eq * t + (p0 - p_eq) * (1.0 - std::exp(-B * t)) / B;
    };
    FreeRollIntegrator roll(FreeRollLevel{0.0, phi0, p0, A - B * p0});
    DampingErrors e;
    for (int n = 1; n <= steps; ++n) {
        const FreeRollLevel p = roll.predict(dt);
        e.predicted_rate = std::max(e.predicted_rate, std::abs(p.rate - exact_rate(p.time)));
        roll.correct(p.time, A - B * p.rate);
        e.rate = std::max(e.rate, std::abs(roll.now().rate - exact_rate(p.time)));
        e.phi = std::max(e.phi, std::abs(roll.now().phi - exact_phi(p.time)));
    }
    return e;
}

TEST(FreeRoll, IsSecondOrderOnLinearRollDamping) {
    // Measured: the largest rate errors 8.2e-4, 2.0e-4, 4.8e-5, 1.2e-5, 3.0e-6 over 20 to 320
    // steps (orders 2.07, 2.02, 2.01, 2.00), the predicted rate's 1.98, 1.99, 1.99, 2.00; the
    // angle's approach 2 from above (2.30, 2.18, 2.10, 2.05: the first step's Euler predictor
    // leaves a term of higher order that the coarse steps still see).
    const std::vector<int> steps{20, 40, 80, 160, 320};
    std::vector<DampingErrors> errors;
    for (int n : steps) errors.push_back(damping_errors(n));
    for (std::size_t k = 1; k < errors.size(); ++k) {
        const std::string halving = "order from " + std::to_string(steps[k - 1]) + " to " +
                                    std::to_string(steps[k]) + " steps over 2 tau";
        const double rate = std::log2(errors[k - 1].rate / errors[k].rate);
        const double phi = std::log2(errors[k - 1].phi / errors[k].phi);
        const double predicted = std::log2(errors[k - 1].predicted_rate / errors[k].predicted_rate);
        EXPECT_TRUE(table().record("linear roll damping", "rate, " + halving, 2.0, rate, 0.1))
            << rate;
        const bool finest = k + 1 == errors.size();
        EXPECT_TRUE(table().record("linear roll damping", "angle, " + halving, 2.0, phi,
                                   finest ? 0.1 : 0.35))
            << phi;
        EXPECT_TRUE(table().record("linear roll damping", "predicted rate, " + halving, 2.0,
                                   predicted, 0.1))
            << predicted;
    }
    // 40 steps over two time constants (dt = tau / 20): the rate within 1e-4 of its change 2.5.
    EXPECT_TRUE(table().record("linear roll damping", "largest rate error, dt = tau / 20", 0.0,
                               errors[1].rate, 2.5e-4))
        << errors[1].rate;
}

/// The largest |p| over `steps` steps of dp/dt = -p / tau from p = 1 with dt = `ratio` tau.
double largest_rate(double ratio, int steps) {
    FreeRollIntegrator roll(FreeRollLevel{0.0, 0.0, 1.0, -1.0});
    double largest = 0.0;
    for (int n = 1; n <= steps; ++n) {
        const FreeRollLevel p = roll.predict(ratio);
        roll.correct(p.time, -p.rate);
        largest = std::max(largest, std::abs(roll.now().rate));
    }
    return largest;
}

TEST(FreeRoll, IsStableUpToHalfATimeConstantAStep) {
    // The PEC pair's step (state p_n, a_n, a_{n-1}) has a spectral radius 1 at dt = tau / 2.
    EXPECT_LT(largest_rate(0.1, 400), 1.0);
    EXPECT_LT(largest_rate(0.45, 400), 1.0);
    EXPECT_GT(largest_rate(0.55, 400), 1e3);
}

TEST(FreeRoll, AResumedIntegratorContinuesBitForBit) {
    auto acceleration = [](const FreeRollLevel& p) { return 0.3 - 1.7 * p.rate + 0.1 * p.phi; };
    FreeRollIntegrator whole(FreeRollLevel{0.0, 1.0, 0.2, 0.0});
    for (int n = 0; n < 5; ++n)
        whole.correct(whole.predict(0.07).time, acceleration(whole.predict(0.07)));
    FreeRollIntegrator resumed(whole.now(), whole.before());
    for (int n = 0; n < 5; ++n) {
        const FreeRollLevel a = whole.predict(0.07), b = resumed.predict(0.07);
        EXPECT_EQ(a, b);
        whole.correct(a.time, acceleration(a));
        resumed.correct(b.time, acceleration(b));
        EXPECT_EQ(whole.now(), resumed.now());
    }
    EXPECT_THROW(FreeRollIntegrator(whole.before().value(), whole.now()), std::logic_error);
    EXPECT_THROW(whole.correct(whole.now().time, 0.0), std::logic_error);
}

} // namespace
} // namespace cartwheel
