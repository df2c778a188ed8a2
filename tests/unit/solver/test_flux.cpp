// Numerical fluxes in ALE form (solver/flux): consistency with the exact ALE flux, van Leer's
// split identities and smoothness, upwinding, rotational and Galilean invariance,
// conservation under a reversed face, HLLC's exact stationary contact, the dispatcher.
#include "solver/flux/numerical_flux.hpp"

#include "common/core/error.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <type_traits>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

namespace cartwheel {
namespace {

const Gas air{1.4};

template <int Dim> Vec<Dim> unit(Vec<Dim> v) { return v.normalized(); }

/// A fixed, non-axis-aligned unit normal.
template <int Dim> Vec<Dim> tilted_normal() {
    if constexpr (Dim == 2) {
        return unit<2>(Vec2(0.6, -0.8));
    } else {
        return unit<3>(Vec3(0.3, -0.5, 0.81));
    }
}

/// A state with velocity `normal_velocity` along `n` plus a tangential part.
template <int Dim> Primitive<Dim> state(double rho, double p, double normal_velocity,
                                        const Vec<Dim>& n, double tangential = 0.37) {
    Vec<Dim> t = Vec<Dim>::Zero();
    t[0] = -n[1];
    t[1] = n[0]; // t . n = 0
    if constexpr (Dim == 3) t += 0.2 * n.cross(t);
    Primitive<Dim> w;
    w.rho = rho;
    w.p = p;
    w.u = normal_velocity * n + tangential * t;
    return w;
}

/// A state whose normal Mach number relative to a face moving with `face_speed` is `mach`.
template <int Dim> Primitive<Dim> state_with_relative_mach(double mach, double face_speed,
                                                           const Vec<Dim>& n, double rho = 1.3,
                                                           double p = 0.9) {
    const double a = std::sqrt(air.gamma * p / rho);
    return state<Dim>(rho, p, mach * a + face_speed, n);
}

/// |a - b| <= tol * max(1, |ale flux scale|), componentwise, with a message.
template <int Dim> void expect_flux_near(const Conserved<Dim>& got, const Conserved<Dim>& expected,
                                         double tol, const std::string& what) {
    const double scale = std::max(1.0, expected.cwiseAbs().maxCoeff());
    for (int k = 0; k < Dim + 2; ++k) {
        EXPECT_NEAR(got[k], expected[k], tol * scale)
            << what << ": component " << k << "\n got      " << got.transpose() << "\n expected "
            << expected.transpose();
    }
}

const std::array<FluxScheme, 2> schemes{FluxScheme::van_leer, FluxScheme::hllc};

std::string label(FluxScheme scheme, int dim) {
    return std::string(flux_scheme_name(scheme)) + " " + std::to_string(dim) + "D";
}

template <typename T> class FluxTest : public ::testing::Test {};
using Dimensions = ::testing::Types<std::integral_constant<int, 2>, std::integral_constant<int, 3>>;
TYPED_TEST_SUITE(FluxTest, Dimensions);

// F(w, w) is the exact ALE flux (paper Eq. 2): subsonic, transonic, supersonic either way,
// fixed and moving faces, for both schemes.
TYPED_TEST(FluxTest, ConsistentWithExactAleFlux) {
    constexpr int Dim = TypeParam::value;
    const Vec<Dim> n = tilted_normal<Dim>();
    for (const FluxScheme scheme : schemes) {
        for (const double face_speed : {0.0, 0.35, -0.8}) {
            for (const double mach : {-2.5, -1.0, -0.6, 0.0, 0.2, 0.99, 1.0, 1.7}) {
                const auto w = state_with_relative_mach<Dim>(mach, face_speed, n);
                expect_flux_near<Dim>(numerical_flux(scheme, air, w, w, n, face_speed),
                                      ale_flux(air, w, n, face_speed), 1e-14,
                                      label(scheme, Dim) + " M=" + std::to_string(mach) +
                                          " s=" + std::to_string(face_speed));
            }
        }
    }
}

// The exact ALE flux itself, written out once by hand: rho q, rho q u + p n, rho q E + p u.n.
TYPED_TEST(FluxTest, ExactAleFluxIsPaperEquationTwo) {
    constexpr int Dim = TypeParam::value;
    const Vec<Dim> n = tilted_normal<Dim>();
    const auto w = state<Dim>(1.2, 0.8, 0.4, n);
    const double s = 0.25;
    const double q = w.u.dot(n) - s;
    const double rho_e = w.p / (air.gamma - 1.0) + 0.5 * w.rho * w.u.squaredNorm();
    Conserved<Dim> expected;
    expected[0] = w.rho * q;
    expected.template segment<Dim>(1) = w.rho * q * w.u + w.p * n;
    expected[Dim + 1] = q * rho_e + w.p * w.u.dot(n);
    expect_flux_near<Dim>(ale_flux(air, w, n, s), expected, 1e-15, "ale_flux");
}

// F+(w) + F-(w) = exact ALE flux for every relative Mach number, including exactly +-1.
TYPED_TEST(FluxTest, VanLeerSplitFluxesSumToExactFlux) {
    constexpr int Dim = TypeParam::value;
    const Vec<Dim> n = tilted_normal<Dim>();
    for (const double face_speed : {0.0, 0.6, -1.1}) {
        for (double mach = -3.0; mach <= 3.0; mach += 0.125) {
            const auto w = state_with_relative_mach<Dim>(mach, face_speed, n);
            const Conserved<Dim> sum = van_leer_forward_flux(air, w, n, face_speed) +
                                       van_leer_backward_flux(air, w, n, face_speed);
            expect_flux_near<Dim>(sum, ale_flux(air, w, n, face_speed), 1e-14,
                                  "F+ + F- at M=" + std::to_string(mach));
        }
    }
}

// Upwind of the sonic points each half is all or nothing: F- = 0 and F+ = exact flux for
// M >= 1, the reverse for M <= -1 (just past the switch as well as far from it).
TYPED_TEST(FluxTest, VanLeerSplitFluxIsAllOrNothingBeyondSonic) {
    constexpr int Dim = TypeParam::value;
    const Vec<Dim> n = tilted_normal<Dim>();
    const double s = -0.45;
    for (const double mach : {1.0, 1.001, 1.01, 1.2, 2.5}) {
        for (const int sign : {+1, -1}) {
            const auto w = state_with_relative_mach<Dim>(sign * mach, s, n);
            const Conserved<Dim> with_flow = sign > 0 ? van_leer_forward_flux(air, w, n, s)
                                                      : van_leer_backward_flux(air, w, n, s);
            const Conserved<Dim> against_flow = sign > 0 ? van_leer_backward_flux(air, w, n, s)
                                                         : van_leer_forward_flux(air, w, n, s);
            const std::string what = "M=" + std::to_string(sign * mach);
            expect_flux_near<Dim>(with_flow, ale_flux(air, w, n, s), 1e-15, what);
            // (zero to round-off at M = 1, where the state's Mach number is 1 +- 1 ulp)
            expect_flux_near<Dim>(against_flow, Conserved<Dim>::Zero(), 1e-15, what);
        }
    }
}

// For a fixed face the ALE splitting is the classical van Leer mass and momentum splitting with
// Haenel's energy flux f+- H (re-implemented here independently, in normal/tangential form).
TYPED_TEST(FluxTest, VanLeerReducesToClassicalSplittingOnFixedFace) {
    constexpr int Dim = TypeParam::value;
    const Vec<Dim> n = tilted_normal<Dim>();
    const double g = air.gamma;
    for (double mach = -0.95; mach < 1.0; mach += 0.05) {
        const auto w = state_with_relative_mach<Dim>(mach, 0.0, n);
        const double a = air.sound_speed(w);
        const double un = w.u.dot(n);
        const Vec<Dim> ut = w.u - un * n;
        const double h = air.total_enthalpy(w);
        for (const int sign : {+1, -1}) {
            const double fm = sign * w.rho * a * (mach + sign) * (mach + sign) / 4.0;
            Conserved<Dim> classical;
            classical[0] = fm;
            classical.template segment<Dim>(1) =
                fm * ((g - 1.0) * un + sign * 2.0 * a) / g * n + fm * ut;
            classical[Dim + 1] = fm * h;
            const Conserved<Dim> got = sign > 0 ? van_leer_forward_flux(air, w, n, 0.0)
                                                : van_leer_backward_flux(air, w, n, 0.0);
            expect_flux_near<Dim>(got, classical, 1e-14,
                                  "classical split " + std::to_string(sign) +
                                      " at M=" + std::to_string(mach));
        }
    }
}

// Relative |M| >= 1 on both sides: the flux is the exact ALE flux of the upwind state. The
// moving-face cases are subsonic in the inertial frame and supersonic relative to the face.
TYPED_TEST(FluxTest, SupersonicRelativeFlowIsFullyUpwind) {
    constexpr int Dim = TypeParam::value;
    const Vec<Dim> n = tilted_normal<Dim>();
    for (const FluxScheme scheme : schemes) {
        for (const double face_speed : {0.0, -0.9, 0.9}) {
            // Flow through the face from left to right.
            auto left = state_with_relative_mach<Dim>(1.4, face_speed, n, 1.0, 0.714);
            auto right = state_with_relative_mach<Dim>(1.9, face_speed, n, 0.6, 0.5);
            expect_flux_near<Dim>(numerical_flux(scheme, air, left, right, n, face_speed),
                                  ale_flux(air, left, n, face_speed), 1e-14,
                                  label(scheme, Dim) +
                                      " rightward s=" + std::to_string(face_speed));
            // From right to left.
            left = state_with_relative_mach<Dim>(-1.8, face_speed, n, 0.6, 0.5);
            right = state_with_relative_mach<Dim>(-1.3, face_speed, n, 1.0, 0.714);
            expect_flux_near<Dim>(numerical_flux(scheme, air, left, right, n, face_speed),
                                  ale_flux(air, right, n, face_speed), 1e-14,
                                  label(scheme, Dim) + " leftward s=" + std::to_string(face_speed));
        }
    }
    // The face speed matters: at rest, inertial normal velocity 0.5 a is subsonic, so the flux
    // takes something from the right state; with s = -0.9 a it is M = 1.4 relative: pure left.
    const auto left = state<Dim>(1.0, 1.0 / 1.4, 0.5, n);
    const auto right = state<Dim>(0.5, 0.3, 0.5, n);
    for (const FluxScheme scheme : schemes) {
        const Conserved<Dim> fixed = numerical_flux(scheme, air, left, right, n, 0.0);
        EXPECT_GT((fixed - ale_flux(air, left, n, 0.0)).norm(), 1e-3) << label(scheme, Dim);
        expect_flux_near<Dim>(numerical_flux(scheme, air, left, right, n, -0.9),
                              ale_flux(air, left, n, -0.9), 1e-14, label(scheme, Dim));
    }
}

// Rotating both states and the normal rotates the momentum flux and keeps mass and energy.
TYPED_TEST(FluxTest, RotationallyInvariant) {
    constexpr int Dim = TypeParam::value;
    Eigen::Matrix<double, Dim, Dim> rotation;
    if constexpr (Dim == 2) {
        rotation = Eigen::Rotation2Dd(1.1).toRotationMatrix();
    } else {
        rotation = Eigen::AngleAxisd(2.3, Vec3(1.0, -2.0, 0.5).normalized()).toRotationMatrix();
    }
    const Vec<Dim> n = tilted_normal<Dim>();
    const auto left = state<Dim>(1.1, 0.75, 0.3, n, 0.4);
    const auto right = state<Dim>(0.8, 0.6, -0.2, n, -0.3);
    for (const FluxScheme scheme : schemes) {
        for (const double face_speed : {0.0, 0.45}) {
            const Conserved<Dim> f = numerical_flux(scheme, air, left, right, n, face_speed);
            auto rotated_left = left;
            auto rotated_right = right;
            rotated_left.u = rotation * left.u;
            rotated_right.u = rotation * right.u;
            const Conserved<Dim> rotated_f = numerical_flux(
                scheme, air, rotated_left, rotated_right, (rotation * n).eval(), face_speed);
            Conserved<Dim> expected = f;
            expected.template segment<Dim>(1) = rotation * f.template segment<Dim>(1);
            expect_flux_near<Dim>(rotated_f, expected, 1e-14, label(scheme, Dim));
        }
    }
}

// Galilean consistency. Let w' = w with u' = u - s n (the states seen from the face's frame).
// The ALE flux is the Galilean image of the fixed-face flux of w' (ale_flux.hpp):
//   mass: F_m(w, s) = F_m(w', 0)
//   momentum: F_mom(w, s) = F_mom(w', 0) + s n F_m(w', 0)
//   energy: F_E(w, s) = F_E(w', 0) + s n . F_mom(w', 0) + s^2/2 F_m(w', 0)
// (rho q u = rho q (u' + s n); rho q E = rho q (E' + s u'.n + s^2/2); p u.n = p q + p s).
// Both numerical fluxes must transform the same way, with any two states.
TYPED_TEST(FluxTest, MovingFaceIsGalileanImageOfFixedFace) {
    constexpr int Dim = TypeParam::value;
    const Vec<Dim> n = tilted_normal<Dim>();
    const std::array<std::array<double, 6>, 4> pairs{{
        // rho_L, p_L, un_L, rho_R, p_R, un_R (inertial normal velocities)
        {1.0, 0.714, 0.3, 0.7, 0.5, 0.1},
        {1.4, 1.2, -0.2, 0.5, 0.3, 0.6},
        {2.0, 2.5, 1.5, 1.0, 0.7, 0.9},
        {0.9, 0.6, -0.9, 1.1, 0.8, -1.6},
    }};
    for (const FluxScheme scheme : schemes) {
        for (const auto& c : pairs) {
            for (const double s : {0.4, -0.75, 1.3}) {
                const auto left = state<Dim>(c[0], c[1], c[2], n, 0.3);
                const auto right = state<Dim>(c[3], c[4], c[5], n, -0.5);
                auto left_moving_frame = left;
                auto right_moving_frame = right;
                left_moving_frame.u -= s * n;
                right_moving_frame.u -= s * n;
                const Conserved<Dim> moving = numerical_flux(scheme, air, left, right, n, s);
                const Conserved<Dim> fixed =
                    numerical_flux(scheme, air, left_moving_frame, right_moving_frame, n, 0.0);
                Conserved<Dim> expected = fixed;
                expected.template segment<Dim>(1) += s * fixed[0] * n;
                expected[Dim + 1] +=
                    s * n.dot(fixed.template segment<Dim>(1)) + 0.5 * s * s * fixed[0];
                expect_flux_near<Dim>(moving, expected, 2e-14,
                                      label(scheme, Dim) + " s=" + std::to_string(s));
            }
        }
    }
}

// Conservation: the flux seen from the other cell (states swapped, normal and face speed
// reversed) is the negative.
TYPED_TEST(FluxTest, ReversedFaceGivesOppositeFlux) {
    constexpr int Dim = TypeParam::value;
    const Vec<Dim> n = tilted_normal<Dim>();
    const auto left = state<Dim>(1.3, 0.9, 0.45, n, 0.2);
    const auto right = state<Dim>(0.6, 0.4, -0.35, n, 0.7);
    for (const FluxScheme scheme : schemes) {
        for (const double s : {0.0, 0.3, -1.2}) {
            const Conserved<Dim> forward = numerical_flux(scheme, air, left, right, n, s);
            const Conserved<Dim> backward =
                numerical_flux(scheme, air, right, left, (-n).eval(), -s);
            expect_flux_near<Dim>(backward, (-forward).eval(), 1e-14, label(scheme, Dim));
        }
    }
}

// HLLC resolves a contact (with shear) at rest relative to the face exactly: different
// density and tangential velocity, same pressure, zero relative normal velocity -> zero mass
// flux, momentum p n, energy p s (the pressure's work on the moving face).
TYPED_TEST(FluxTest, HllcKeepsStationaryContactExactly) {
    constexpr int Dim = TypeParam::value;
    const Vec<Dim> n = tilted_normal<Dim>();
    const double p = 0.8;
    for (const double s : {0.0, 0.5, -0.25}) {
        const auto left = state<Dim>(1.5, p, s, n, 0.6);
        const auto right = state<Dim>(0.3, p, s, n, -0.9);
        const Conserved<Dim> f = hllc_flux(air, left, right, n, s);
        Conserved<Dim> expected = Conserved<Dim>::Zero();
        expected.template segment<Dim>(1) = p * n;
        expected[Dim + 1] = p * s;
        expect_flux_near<Dim>(f, expected, 1e-15, "hllc contact s=" + std::to_string(s));
        // Van Leer, by contrast, diffuses it (a mass flux of the order of the density jump).
        EXPECT_GT(std::abs(van_leer_flux(air, left, right, n, s)[0]), 1e-2);
    }
}

// Van Leer's split fluxes are continuous with a continuous derivative across M = +-1, where
// the formula changes: values and one-sided difference quotients agree either side.
TYPED_TEST(FluxTest, VanLeerSplitFluxIsSmoothAtSonicPoints) {
    constexpr int Dim = TypeParam::value;
    const Vec<Dim> n = tilted_normal<Dim>();
    const double s = 0.3;
    const double h = 1e-5;
    auto split = [&](int sign, double mach) {
        const auto w = state_with_relative_mach<Dim>(mach, s, n);
        return sign > 0 ? van_leer_forward_flux(air, w, n, s)
                        : van_leer_backward_flux(air, w, n, s);
    };
    for (const int sign : {+1, -1}) {
        for (const double sonic : {-1.0, 1.0}) {
            const Conserved<Dim> below = split(sign, sonic - h);
            const Conserved<Dim> at = split(sign, sonic);
            const Conserved<Dim> above = split(sign, sonic + h);
            const std::string what =
                "F" + std::string(sign > 0 ? "+" : "-") + " at M=" + std::to_string(sonic);
            // Continuous: the jump over 2h is O(h).
            expect_flux_near<Dim>(above, below, 10.0 * h, what + " value");
            // Differentiable: the one-sided slopes agree to O(h) (a kink would leave O(1)).
            const Conserved<Dim> slope_below = (at - below) / h;
            const Conserved<Dim> slope_above = (above - at) / h;
            expect_flux_near<Dim>(slope_above, slope_below, 20.0 * h, what + " slope");
        }
    }
}

// Strong but physical jumps (density ratio 1000, Mach 8 against a near vacuum) give finite
// fluxes with the floating-point traps on.
TYPED_TEST(FluxTest, StrongJumpsStayFinite) {
    constexpr int Dim = TypeParam::value;
    const Vec<Dim> n = tilted_normal<Dim>();
    const auto dense = state<Dim>(10.0, 50.0, 8.0, n, 1.0);
    const auto thin = state<Dim>(0.01, 0.001, -3.0, n, -2.0);
    for (const FluxScheme scheme : schemes) {
        for (const double s : {0.0, 2.0}) {
            EXPECT_TRUE(numerical_flux(scheme, air, dense, thin, n, s).allFinite());
            EXPECT_TRUE(numerical_flux(scheme, air, thin, dense, n, s).allFinite());
        }
    }
}

// The whole-face form the residual calls (area vector A = |A| n, swept volume rate s |A|)
// is |A| times the per-unit-area flux, on both sides of the sonic points and on a moving
// face, for areas from 1e-9 to 1e3 (cut-cell slivers to coarse faces), with no unit normal.
TYPED_TEST(FluxTest, VanLeerFaceFluxIsAreaTimesUnitFlux) {
    constexpr int Dim = TypeParam::value;
    const Vec<Dim> n = tilted_normal<Dim>();
    for (const double magnitude : {1e-9, 0.37, 1e3}) {
        for (const double s : {0.0, 0.35, -0.8}) {
            for (const double mach : {-2.5, -1.0, -0.999, -0.6, 0.0, 0.2, 0.999, 1.0, 1.7}) {
                const auto left = state_with_relative_mach<Dim>(mach, s, n);
                const auto right = state_with_relative_mach<Dim>(0.8 * mach - 0.1, s, n, 0.9, 1.1);
                const Conserved<Dim> expected = magnitude * van_leer_flux(air, left, right, n, s);
                const Conserved<Dim> got =
                    van_leer_face_flux(air, left, right, Vec<Dim>(magnitude * n), magnitude * s);
                for (int k = 0; k < Dim + 2; ++k)
                    EXPECT_NEAR(got[k], expected[k],
                                1e-14 * magnitude *
                                    std::max(1.0, std::abs(expected[k] / magnitude)))
                        << "|A|=" << magnitude << " s=" << s << " M=" << mach << " component " << k;
            }
        }
    }
}

TYPED_TEST(FluxTest, DispatcherCallsTheNamedScheme) {
    constexpr int Dim = TypeParam::value;
    const Vec<Dim> n = tilted_normal<Dim>();
    const auto left = state<Dim>(1.3, 0.9, 0.45, n, 0.2);
    const auto right = state<Dim>(0.6, 0.4, -0.35, n, 0.7);
    EXPECT_EQ(numerical_flux(FluxScheme::van_leer, air, left, right, n, 0.2),
              van_leer_flux(air, left, right, n, 0.2));
    EXPECT_EQ(numerical_flux(FluxScheme::hllc, air, left, right, n, 0.2),
              hllc_flux(air, left, right, n, 0.2));
    // The two schemes do differ on this jump (the dispatcher is not trivially right).
    EXPECT_GT(
        (van_leer_flux(air, left, right, n, 0.2) - hllc_flux(air, left, right, n, 0.2)).norm(),
        1e-3);
}

TEST(FluxScheme, NamesRoundTripAndUnknownNamesAreRefused) {
    EXPECT_EQ(flux_scheme_from_name("van_leer"), FluxScheme::van_leer);
    EXPECT_EQ(flux_scheme_from_name("hllc"), FluxScheme::hllc);
    for (const FluxScheme scheme : schemes) {
        EXPECT_EQ(flux_scheme_from_name(flux_scheme_name(scheme)), scheme);
    }
    EXPECT_THROW(flux_scheme_from_name("roe"), InputError);
    EXPECT_THROW(flux_scheme_from_name("HLLC"), InputError);
    try {
        flux_scheme_from_name("ausm");
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("ausm"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("solver.flux"), std::string::npos);
    }
}

} // namespace
} // namespace cartwheel
