// Boundary ghost states (solver/boundary): moving slip walls and symmetry planes through both
// numerical fluxes (zero mass flux, no shear, energy flux = the wall pressure's work, wall
// pressure close to the interior's), and the characteristic far field in its four regimes.
#include "solver/boundary/boundary_states.hpp"
#include "solver/flux/numerical_flux.hpp"

#include <array>
#include <cmath>
#include <string>
#include <type_traits>

#include <gtest/gtest.h>

namespace cartwheel {
namespace {

const Gas air{1.4};

template <int Dim> Vec<Dim> wall_normal() {
    if constexpr (Dim == 2) {
        return Vec2(-0.28, 0.96);
    } else {
        return Vec3(0.48, 0.6, -0.64);
    }
}

template <int Dim> Vec<Dim> some_velocity(double a, double b, double c) {
    if constexpr (Dim == 2) {
        return Vec2(a, b + c);
    } else {
        return Vec3(a, b, c);
    }
}

/// Interior state whose normal velocity relative to a wall moving with `wall_velocity` is
/// `mach` times its sound speed (positive: towards the wall), with some tangential velocity.
template <int Dim>
Primitive<Dim> state_near_wall(double mach, const Vec<Dim>& n, const Vec<Dim>& wall_velocity) {
    Primitive<Dim> w;
    w.rho = 0.9;
    w.p = 0.65;
    const double a = air.sound_speed(w);
    const Vec<Dim> along = some_velocity<Dim>(0.7, -0.3, 0.2);
    const Vec<Dim> tangential = along - along.dot(n) * n;
    w.u = wall_velocity + tangential +
          (mach * a - (wall_velocity + tangential).dot(n) + wall_velocity.dot(n)) * n;
    return w;
}

void expect_state_near(const auto& got, const auto& expected, double tol, const std::string& what) {
    EXPECT_NEAR(got.rho, expected.rho, tol) << what;
    EXPECT_NEAR(got.p, expected.p, tol) << what;
    EXPECT_LE((got.u - expected.u).norm(), tol)
        << what << ": u " << got.u.transpose() << " expected " << expected.u.transpose();
}

const std::array<FluxScheme, 2> schemes{FluxScheme::van_leer, FluxScheme::hllc};

template <typename T> class BoundaryTest : public ::testing::Test {};
using Dimensions = ::testing::Types<std::integral_constant<int, 2>, std::integral_constant<int, 3>>;
TYPED_TEST_SUITE(BoundaryTest, Dimensions);

// The ghost reverses the normal velocity relative to the wall, keeps the tangential velocity,
// density and pressure; mirroring twice gives back the interior.
TYPED_TEST(BoundaryTest, WallGhostMirrorsRelativeNormalVelocity) {
    constexpr int Dim = TypeParam::value;
    const Vec<Dim> n = wall_normal<Dim>();
    const Vec<Dim> v_wall = some_velocity<Dim>(0.2, -0.4, 0.3);
    const auto interior = state_near_wall<Dim>(0.3, n, v_wall);
    const auto ghost = wall_ghost_state(interior, n, v_wall);
    EXPECT_EQ(ghost.rho, interior.rho);
    EXPECT_EQ(ghost.p, interior.p);
    EXPECT_NEAR((ghost.u - v_wall).dot(n), -(interior.u - v_wall).dot(n), 1e-15);
    const Vec<Dim> tangential_change = (ghost.u - interior.u) - (ghost.u - interior.u).dot(n) * n;
    EXPECT_LE(tangential_change.norm(), 1e-15);
    expect_state_near(wall_ghost_state(ghost, n, v_wall), interior, 1e-15, "mirrored twice");
}

// Interior and ghost through either scheme at face speed v_w . n: no mass through the wall, a
// momentum flux along the normal only (slip: no shear), and energy flux = (n . momentum flux)
// (v_w . n), i.e. the work of the wall pressure and no energy flux relative to the wall.
// For fixed and moving walls, flow towards and away from the wall.
TYPED_TEST(BoundaryTest, WallFluxHasNoMassNoShearAndOnlyPressureWork) {
    constexpr int Dim = TypeParam::value;
    const Vec<Dim> n = wall_normal<Dim>();
    const std::array<Vec<Dim>, 3> wall_velocities{Vec<Dim>::Zero().eval(),
                                                  some_velocity<Dim>(0.5, -0.2, 0.4),
                                                  some_velocity<Dim>(-1.5, 0.9, 0.1)};
    for (const FluxScheme scheme : schemes) {
        for (const Vec<Dim>& v_wall : wall_velocities) {
            for (const double mach : {-0.4, -0.05, 0.0, 0.05, 0.4}) {
                const auto interior = state_near_wall<Dim>(mach, n, v_wall);
                const auto ghost = wall_ghost_state(interior, n, v_wall);
                const double face_speed = v_wall.dot(n);
                const Conserved<Dim> f =
                    numerical_flux(scheme, air, interior, ghost, n, face_speed);
                const std::string what = std::string(flux_scheme_name(scheme)) +
                                         " M=" + std::to_string(mach) +
                                         " s=" + std::to_string(face_speed);
                const Vec<Dim> momentum = f.template segment<Dim>(1);
                const double wall_pressure = momentum.dot(n);
                EXPECT_NEAR(f[0], 0.0, 1e-15) << what;
                EXPECT_LE((momentum - wall_pressure * n).norm(), 1e-15) << what;
                EXPECT_NEAR(f[Dim + 1], wall_pressure * face_speed, 1e-15) << what;
                EXPECT_GT(wall_pressure, 0.0) << what;
            }
        }
    }
}

// The wall pressure p_w (n . momentum flux) is the interior pressure for zero normal velocity,
// within 3% of it for |M| <= 0.01, and grows linearly with the normal Mach number M as the
// header says: HLLC p (1 + gamma M) (acoustic), van Leer p (1 + (3 + gamma) M / 2).
TYPED_TEST(BoundaryTest, WallPressureFollowsInteriorPressure) {
    constexpr int Dim = TypeParam::value;
    const Vec<Dim> n = wall_normal<Dim>();
    const Vec<Dim> v_wall = some_velocity<Dim>(0.3, 0.1, -0.6);
    for (const FluxScheme scheme : schemes) {
        const double slope = scheme == FluxScheme::hllc ? air.gamma : (3.0 + air.gamma) / 2.0;
        auto wall_pressure = [&](double mach) {
            const auto interior = state_near_wall<Dim>(mach, n, v_wall);
            const auto ghost = wall_ghost_state(interior, n, v_wall);
            const Conserved<Dim> f = numerical_flux(scheme, air, interior, ghost, n, v_wall.dot(n));
            return f.template segment<Dim>(1).dot(n) / interior.p;
        };
        const std::string what(flux_scheme_name(scheme));
        EXPECT_NEAR(wall_pressure(0.0), 1.0, 1e-14) << what;
        for (const double mach : {-0.01, -0.003, 0.003, 0.01}) {
            EXPECT_NEAR(wall_pressure(mach), 1.0, 0.03) << what << " M=" << mach;
        }
        for (const double mach : {-1e-4, 1e-4}) {
            EXPECT_NEAR((wall_pressure(mach) - 1.0) / mach, slope, 1e-3) << what << " M=" << mach;
        }
    }
}

// A symmetry plane is a wall at rest: its ghost and its flux (face speed 0: no mass, no
// energy, momentum along the normal).
TYPED_TEST(BoundaryTest, SymmetryPlaneIsWallAtRest) {
    constexpr int Dim = TypeParam::value;
    const Vec<Dim> n = wall_normal<Dim>();
    const auto interior = state_near_wall<Dim>(0.2, n, Vec<Dim>::Zero().eval());
    const auto ghost = symmetry_ghost_state(interior, n);
    expect_state_near(ghost, wall_ghost_state(interior, n, Vec<Dim>::Zero().eval()), 0.0,
                      "symmetry");
    for (const FluxScheme scheme : schemes) {
        const Conserved<Dim> f = numerical_flux(scheme, air, interior, ghost, n, 0.0);
        EXPECT_NEAR(f[0], 0.0, 1e-15);
        EXPECT_NEAR(f[Dim + 1], 0.0, 1e-15);
        EXPECT_LE((f.template segment<Dim>(1) - f.template segment<Dim>(1).dot(n) * n).norm(),
                  1e-15);
    }
}

/// Freestream of Mach `mach` along `direction` (normalised here).
template <int Dim> Primitive<Dim> freestream(double mach, const Vec<Dim>& direction) {
    return freestream_state<Dim>(air, mach, direction.normalized().eval());
}

/// Outward normal making the freestream's normal Mach number `normal_mach` (|.| <= mach).
template <int Dim> Vec<Dim> normal_for(double mach, double normal_mach, const Vec<Dim>& direction) {
    const Vec<Dim> d = direction.normalized();
    Vec<Dim> t = Vec<Dim>::Zero();
    t[0] = -d[1];
    t[1] = d[0];
    t.normalize();
    const double c = normal_mach / mach;
    return (c * d + std::sqrt(1.0 - c * c) * t).normalized();
}

double outgoing_invariant(double q, double a) { return q + 2.0 * a / (air.gamma - 1.0); }
double incoming_invariant(double q, double a) { return q - 2.0 * a / (air.gamma - 1.0); }

// With the freestream as interior, the ghost is the freestream in all four regimes (supersonic
// and subsonic inflow and outflow), fixed and moving faces.
TYPED_TEST(BoundaryTest, FarfieldKeepsFreestreamInEveryRegime) {
    constexpr int Dim = TypeParam::value;
    const Vec<Dim> direction = some_velocity<Dim>(1.0, 0.2, 0.1);
    struct Regime {
        double mach, normal_mach;
        const char* name;
    };
    const std::array<Regime, 4> regimes{{{2.0, -1.6, "supersonic inflow"},
                                         {2.0, 1.6, "supersonic outflow"},
                                         {0.6, -0.5, "subsonic inflow"},
                                         {0.6, 0.5, "subsonic outflow"}}};
    for (const Regime& r : regimes) {
        for (const double face_speed : {0.0, 0.02}) {
            const auto w = freestream<Dim>(r.mach, direction);
            const Vec<Dim> n = normal_for<Dim>(r.mach, r.normal_mach, direction);
            expect_state_near(farfield_ghost_state(air, w, w, n, face_speed), w, 1e-14,
                              std::string(r.name) + " s=" + std::to_string(face_speed));
        }
    }
}

// Supersonic: the ghost is the upwind side exactly, whatever the other side holds.
TYPED_TEST(BoundaryTest, FarfieldSupersonicTakesUpwindSide) {
    constexpr int Dim = TypeParam::value;
    const Vec<Dim> direction = some_velocity<Dim>(1.0, -0.3, 0.2);
    const auto w_inf = freestream<Dim>(2.5, direction);
    // Inflow face: a disturbed but still supersonic-inflow interior; the freestream comes in.
    const Vec<Dim> n_in = normal_for<Dim>(2.5, -2.0, direction);
    Primitive<Dim> interior = w_inf;
    interior.rho = 1.3;
    interior.p = 0.9;
    interior.u = 0.9 * w_inf.u;
    ASSERT_LT(interior.u.dot(n_in), -air.sound_speed(interior));
    expect_state_near(farfield_ghost_state(air, interior, w_inf, n_in), w_inf, 0.0, "inflow");
    // Outflow face: the interior goes out untouched.
    const Vec<Dim> n_out = normal_for<Dim>(2.5, 2.0, direction);
    ASSERT_GT(interior.u.dot(n_out), air.sound_speed(interior));
    expect_state_near(farfield_ghost_state(air, interior, w_inf, n_out), interior, 0.0, "outflow");
    // The regime is relative to the face: gas at rest meets a face moving outwards at 1.5 a as
    // supersonic inflow, and one moving inwards at 1.5 a as supersonic outflow.
    Primitive<Dim> at_rest = w_inf;
    at_rest.u.setZero();
    expect_state_near(farfield_ghost_state(air, at_rest, w_inf, n_out, 1.5), w_inf, 0.0,
                      "moving face, inflow");
    expect_state_near(farfield_ghost_state(air, at_rest, w_inf, n_out, -1.5), at_rest, 0.0,
                      "moving face, outflow");
}

// Subsonic: the outgoing invariant R+ is the interior's, the incoming R- the freestream's
// (relative to the face); entropy p / rho^gamma and tangential velocity come from the interior
// on outflow and from the freestream on inflow.
TYPED_TEST(BoundaryTest, FarfieldSubsonicUsesRiemannInvariants) {
    constexpr int Dim = TypeParam::value;
    const Vec<Dim> direction = some_velocity<Dim>(1.0, 0.25, -0.15);
    const auto w_inf = freestream<Dim>(0.7, direction);
    for (const double normal_mach : {-0.5, 0.5}) {
        for (const double face_speed : {0.0, 0.1}) {
            const Vec<Dim> n = normal_for<Dim>(0.7, normal_mach, direction);
            Primitive<Dim> interior = w_inf;
            interior.rho = 1.05;
            interior.p = 0.74;
            interior.u = w_inf.u + 0.04 * some_velocity<Dim>(0.3, -1.0, 0.5);
            const auto ghost = farfield_ghost_state(air, interior, w_inf, n, face_speed);
            const std::string what =
                "M_n=" + std::to_string(normal_mach) + " s=" + std::to_string(face_speed);
            auto q = [&](const Primitive<Dim>& w) { return w.u.dot(n) - face_speed; };
            const double a_ghost = air.sound_speed(ghost);
            EXPECT_NEAR(outgoing_invariant(q(ghost), a_ghost),
                        outgoing_invariant(q(interior), air.sound_speed(interior)), 1e-13)
                << what;
            EXPECT_NEAR(incoming_invariant(q(ghost), a_ghost),
                        incoming_invariant(q(w_inf), air.sound_speed(w_inf)), 1e-13)
                << what;
            const bool outflow = q(ghost) > 0.0;
            EXPECT_EQ(outflow, normal_mach > 0.0) << what;
            const Primitive<Dim>& upwind = outflow ? interior : w_inf;
            EXPECT_NEAR(air.entropy(ghost), air.entropy(upwind), 1e-13) << what;
            const Vec<Dim> tangential_difference =
                (ghost.u - upwind.u) - (ghost.u - upwind.u).dot(n) * n;
            EXPECT_LE(tangential_difference.norm(), 1e-14) << what;
        }
    }
}

// A violent expansion at the boundary (R+ <= R-, a vacuum) still gives a finite, positive state.
TYPED_TEST(BoundaryTest, FarfieldSurvivesVacuumingInterior) {
    constexpr int Dim = TypeParam::value;
    const Vec<Dim> n = wall_normal<Dim>();
    // Hypersonic outflow outside, nearly empty gas at rest inside (a = 0.12): R+ = 0.59 is
    // below R- = 6 - 5 = 1, no positive boundary sound speed satisfies both.
    const auto w_inf = freestream<Dim>(6.0, n);
    Primitive<Dim> interior;
    interior.rho = 1e-3;
    interior.p = 1e-5;
    interior.u.setZero();
    const auto ghost = farfield_ghost_state(air, interior, w_inf, n);
    EXPECT_GT(ghost.rho, 0.0);
    EXPECT_GT(ghost.p, 0.0);
    EXPECT_TRUE(ghost.u.allFinite());
}

} // namespace
} // namespace cartwheel
