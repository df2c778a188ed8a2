// The batched van Leer flux (solver/flux/van_leer_batch.hpp) against the per-face one it
// vectorises, over every regime a face meets.
#include "solver/flux/van_leer_batch.hpp"

#include "solver/flux/van_leer.hpp"

#include <cmath>
#include <random>
#include <type_traits>
#include <vector>

#include <gtest/gtest.h>

namespace cartwheel {
namespace {

const Gas air{1.4};

template <typename T> class VanLeerBatchTest : public ::testing::Test {};
using Dimensions = ::testing::Types<std::integral_constant<int, 2>, std::integral_constant<int, 3>>;
TYPED_TEST_SUITE(VanLeerBatchTest, Dimensions);

struct Face {
    double rho_left, rho_right, p_left, p_right;
    double mach_left, mach_right; ///< normal Mach numbers relative to the face
    double area, face_speed;
};

/// A face whose sides have the given relative normal Mach numbers along a random direction,
/// with random tangential velocities.
template <int Dim> struct Built {
    Primitive<Dim> left, right;
    Vec<Dim> area;
    double volume_rate;
};
template <int Dim> Built<Dim> build(const Face& f, std::mt19937& random) {
    std::normal_distribution<double> normal;
    Vec<Dim> n;
    for (int d = 0; d < Dim; ++d) n[d] = normal(random);
    n.normalize();
    auto side = [&](double rho, double p, double mach) {
        Primitive<Dim> w;
        w.rho = rho;
        w.p = p;
        Vec<Dim> t;
        for (int d = 0; d < Dim; ++d) t[d] = normal(random);
        t -= t.dot(n) * n;
        w.u = (mach * std::sqrt(air.gamma * p / rho) + f.face_speed) * n + 0.4 * t;
        return w;
    };
    return {side(f.rho_left, f.p_left, f.mach_left), side(f.rho_right, f.p_right, f.mach_right),
            f.area * n, f.face_speed * f.area};
}

// Every regime of each side (supersonic either way, sonic, subsonic, at rest), fixed and moving
// faces, areas from a cut-cell sliver to a coarse face and zero, in batches that are full,
// partial and single: the batch gives van_leer_face_flux's numbers.
TYPED_TEST(VanLeerBatchTest, EqualsThePerFaceFlux) {
    constexpr int Dim = TypeParam::value;
    std::mt19937 random(7);
    std::uniform_real_distribution<double> uniform(0.2, 3.0);
    const std::vector<double> machs{-2.5, -1.0, -0.999, -0.6, 0.0, 1e-12, 0.3, 0.999, 1.0, 1.7};
    std::vector<Built<Dim>> faces;
    for (const double area : {0.0, 1e-9, 0.37, 1e3})
        for (const double speed : {0.0, 0.35, -0.8})
            for (const double ml : machs)
                for (const double mr : machs)
                    faces.push_back(build<Dim>({uniform(random), uniform(random), uniform(random),
                                                uniform(random), ml, mr, area, speed},
                                               random));
    using Batch = FaceStateBatch<Dim>;
    for (const std::size_t batch_size : {Batch::capacity, std::size_t{13}, std::size_t{1}}) {
        std::size_t compared = 0;
        for (std::size_t start = 0; start < faces.size(); start += batch_size) {
            Batch batch;
            batch.size = std::min(batch_size, faces.size() - start);
            for (std::size_t k = 0; k < batch.size; ++k) {
                const Built<Dim>& f = faces[start + k];
                batch.set(k, f.left, f.right, f.area, f.volume_rate);
            }
            van_leer_face_fluxes(air, batch);
            for (std::size_t k = 0; k < batch.size; ++k, ++compared) {
                const Built<Dim>& f = faces[start + k];
                const Conserved<Dim> expected =
                    van_leer_face_flux(air, f.left, f.right, f.area, f.volume_rate);
                const Conserved<Dim> got = batch.flux_of(k);
                ASSERT_TRUE(got.allFinite()) << "face " << start + k;
                const double scale = expected.cwiseAbs().maxCoeff();
                for (int e = 0; e < Dim + 2; ++e)
                    EXPECT_NEAR(got[e], expected[e], 4e-16 * scale)
                        << "face " << start + k << " component " << e << " batch size "
                        << batch_size;
            }
        }
        EXPECT_EQ(compared, faces.size());
    }
}

// The accessors round-trip what set stores.
TYPED_TEST(VanLeerBatchTest, StoresAndReturnsEachFace) {
    constexpr int Dim = TypeParam::value;
    FaceStateBatch<Dim> batch;
    Primitive<Dim> left, right;
    left.rho = 1.1;
    left.p = 0.7;
    right.rho = 0.9;
    right.p = 0.8;
    for (int d = 0; d < Dim; ++d) {
        left.u[d] = 0.1 * (d + 1);
        right.u[d] = -0.2 * (d + 1);
    }
    const Vec<Dim> area = Vec<Dim>::Constant(0.25);
    batch.set(5, left, right, area, 0.125);
    EXPECT_EQ(batch.state(0, 5).rho, 1.1);
    EXPECT_EQ(batch.state(1, 5).p, 0.8);
    EXPECT_EQ(batch.state(1, 5).u, right.u);
    EXPECT_EQ(batch.area_vector(5), area);
    EXPECT_EQ(batch.volume_rate[5], 0.125);
}

} // namespace
} // namespace cartwheel
