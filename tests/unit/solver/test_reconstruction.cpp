// Least-squares gradients and limiters (solver/reconstruction) on hand-built FlowLevels:
// uniform Cartesian grids, grids with a 2:1 refinement jump (a refined island, so the jump runs
// along every axis and round corners), and both with perturbed centroids and volumes, moved
// face centroids and extra wall pieces imitating cut cells (only the data the reconstruction
// reads is imitated: such a level does not close, which it does not need to here).
#include "solver/reconstruction/least_squares.hpp"
#include "solver/reconstruction/limiters.hpp"

#include "tests/support/validation_table.hpp"

#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

using namespace cartwheel;

namespace {

test::ValidationTable& table() {
    static test::ValidationTable t("test_reconstruction");
    return t;
}

// ---------------------------------------------------------------------------------------------
// Levels built from axis-aligned boxes on an integer lattice.

template <int Dim> using Index = std::array<int, Dim>;
template <int Dim> struct Box {
    Index<Dim> lo, hi; ///< lattice corners, hi exclusive
};

/// Calls f(index) for every lattice index in [lo, hi).
template <int Dim, class F> void for_each_index(const Index<Dim>& lo, const Index<Dim>& hi, F f) {
    for (int d = 0; d < Dim; ++d)
        if (lo[d] >= hi[d]) return;
    Index<Dim> p = lo;
    while (true) {
        f(p);
        int d = 0;
        while (d < Dim && ++p[d] == hi[d]) p[d] = lo[d], ++d;
        if (d == Dim) return;
    }
}

/// The level of boxes that tile the lattice [0, lattice)^Dim of spacing `spacing`.
template <int Dim>
FlowLevel<Dim> level_from_boxes(const std::vector<Box<Dim>>& boxes, int lattice, double spacing) {
    const auto flat = [lattice](const Index<Dim>& p) {
        std::size_t i = 0;
        for (int d = Dim - 1; d >= 0; --d) i = i * static_cast<std::size_t>(lattice) + p[d];
        return i;
    };
    std::size_t lattice_cells = 1;
    for (int d = 0; d < Dim; ++d) lattice_cells *= static_cast<std::size_t>(lattice);
    std::vector<std::int32_t> owner(lattice_cells, -1);
    for (std::size_t b = 0; b < boxes.size(); ++b)
        for_each_index<Dim>(boxes[b].lo, boxes[b].hi,
                            [&](const Index<Dim>& p) { owner[flat(p)] = static_cast<int>(b); });

    FlowLevel<Dim> level;
    for (const Box<Dim>& box : boxes) {
        double volume = 1.0;
        Vec<Dim> centre;
        for (int d = 0; d < Dim; ++d) {
            volume *= (box.hi[d] - box.lo[d]) * spacing;
            centre[d] = 0.5 * (box.lo[d] + box.hi[d]) * spacing;
        }
        level.volume.push_back(volume);
        level.centroid.push_back(centre);
        level.refinement_level.push_back(0);
    }
    for (std::size_t b = 0; b < boxes.size(); ++b) {
        const Box<Dim>& box = boxes[b];
        for (int a = 0; a < Dim; ++a) {
            double side_area = 1.0;
            for (int t = 0; t < Dim; ++t)
                if (t != a) side_area *= (box.hi[t] - box.lo[t]) * spacing;
            const auto add_boundary = [&](int side) {
                Vec<Dim> at = level.centroid[b];
                at[a] = (side == 0 ? box.lo[a] : box.hi[a]) * spacing;
                Vec<Dim> area = Vec<Dim>::Zero();
                area[a] = side == 0 ? -side_area : side_area;
                level.boundary_cell.push_back(static_cast<std::int32_t>(b));
                level.boundary_side.push_back(static_cast<std::uint8_t>(2 * a + side));
                level.boundary_area.push_back(area);
                level.boundary_centroid.push_back(at);
            };
            if (box.lo[a] == 0) add_boundary(0);
            if (box.hi[a] == lattice) {
                add_boundary(1);
                continue;
            }
            Index<Dim> lo = box.lo, hi = box.hi;
            lo[a] = box.hi[a];
            hi[a] = box.hi[a] + 1;
            std::vector<std::int32_t> across;
            for_each_index<Dim>(lo, hi,
                                [&](const Index<Dim>& p) { across.push_back(owner[flat(p)]); });
            std::sort(across.begin(), across.end());
            across.erase(std::unique(across.begin(), across.end()), across.end());
            for (const std::int32_t n : across) {
                const Box<Dim>& other = boxes[static_cast<std::size_t>(n)];
                double area = 1.0;
                Vec<Dim> at;
                at[a] = box.hi[a] * spacing;
                for (int t = 0; t < Dim; ++t) {
                    if (t == a) continue;
                    const int l = std::max(box.lo[t], other.lo[t]);
                    const int h = std::min(box.hi[t], other.hi[t]);
                    area *= (h - l) * spacing;
                    at[t] = 0.5 * (l + h) * spacing;
                }
                Vec<Dim> vector = Vec<Dim>::Zero();
                vector[a] = area;
                level.face_cells.push_back({static_cast<std::int32_t>(b), n});
                level.face_area.push_back(vector);
                level.face_centroid.push_back(at);
            }
        }
    }
    return level;
}

/// n^Dim unit cells on [0, 1]^Dim.
template <int Dim> FlowLevel<Dim> uniform_level(int n) {
    std::vector<Box<Dim>> boxes;
    Index<Dim> lo{}, hi{};
    hi.fill(n);
    for_each_index<Dim>(lo, hi, [&](const Index<Dim>& p) {
        Box<Dim> b{p, p};
        for (int d = 0; d < Dim; ++d) ++b.hi[d];
        boxes.push_back(b);
    });
    return level_from_boxes<Dim>(boxes, n, 1.0 / n);
}

/// [0, 1]^Dim with cells of size 1/n, except the island [1/4, 3/4)^Dim refined once (cells of
/// size 1/(2n)): 2:1 jumps on every axis. n a multiple of 4.
template <int Dim> FlowLevel<Dim> jump_level(int n) {
    std::vector<Box<Dim>> boxes;
    Index<Dim> lo{}, hi{};
    hi.fill(n);
    for_each_index<Dim>(lo, hi, [&](const Index<Dim>& coarse) {
        bool inside = true;
        for (int d = 0; d < Dim; ++d)
            inside = inside && coarse[d] >= n / 4 && coarse[d] < 3 * n / 4;
        Index<Dim> clo, chi;
        for (int d = 0; d < Dim; ++d) clo[d] = 2 * coarse[d], chi[d] = 2 * coarse[d] + 2;
        if (!inside) {
            boxes.push_back({clo, chi});
            return;
        }
        for_each_index<Dim>(clo, chi, [&](const Index<Dim>& p) {
            Box<Dim> b{p, p};
            for (int d = 0; d < Dim; ++d) ++b.hi[d];
            boxes.push_back(b);
        });
    });
    return level_from_boxes<Dim>(boxes, 2 * n, 0.5 / n);
}

/// Deterministic uniform numbers (the standard distributions are not portable).
class Random {
  public:
    explicit Random(std::uint64_t seed) : m_engine(seed) {}
    double uniform(double lo, double hi) {
        return lo + (hi - lo) * static_cast<double>(m_engine() >> 11) * 0x1p-53;
    }
    template <int Dim> Vec<Dim> vector(double amplitude) {
        Vec<Dim> v;
        for (int d = 0; d < Dim; ++d) v[d] = uniform(-amplitude, amplitude);
        return v;
    }

  private:
    std::mt19937_64 m_engine;
};

template <int Dim> double cell_size(double volume) { return std::pow(volume, 1.0 / Dim); }

/// splitmix64: a well-mixed hash of `x`.
std::uint64_t mix(std::uint64_t x) {
    x += 0x9e3779b97f4a7c15ull;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
    return x ^ (x >> 31);
}

/// Imitates cut cells: about one cell in five gets a wall piece (centroid within 0.4 h of the
/// cell centroid, any orientation), its centroid moved by up to `amplitude` h per axis and its
/// volume scaled by 0.05 .. 1; the faces of a moved cell have their centroids moved within
/// their plane by up to `amplitude` times the face size. With `every_cell`, all cells (not only
/// those with a wall) are moved so: a distorted mesh, harsher than a real cut-cell mesh, where
/// cells without a wall are whole Cartesian cells. The perturbations are pseudo-random but
/// periodic: they depend on the cell's size class and its position modulo 4 cells, so every
/// refinement holds the same set of local configurations and a max-norm convergence rate is
/// not blurred by ever rarer outliers of a growing sample.
template <int Dim> void imitate_cut_cells(FlowLevel<Dim>& level, double amplitude,
                                          std::uint64_t seed, bool every_cell) {
    const double smallest = *std::min_element(level.volume.begin(), level.volume.end());
    std::vector<std::uint64_t> pattern(level.cell_count());
    std::vector<bool> moved(level.cell_count());
    for (std::size_t c = 0; c < level.cell_count(); ++c) {
        const double h = cell_size<Dim>(level.volume[c]);
        std::uint64_t key = mix(
            seed ^ static_cast<std::uint64_t>(std::lround(std::log2(level.volume[c] / smallest))));
        for (int d = 0; d < Dim; ++d)
            key = mix(key ^ static_cast<std::uint64_t>(
                                std::lround(std::floor(level.centroid[c][d] / h)) % 4));
        pattern[c] = key;
        moved[c] = every_cell || Random(key).uniform(0.0, 1.0) < 0.2;
    }
    for (std::size_t f = 0; f < level.face_count(); ++f) {
        const auto o = static_cast<std::size_t>(level.face_cells[f][0]);
        const auto n = static_cast<std::size_t>(level.face_cells[f][1]);
        if (!moved[o] && !moved[n]) continue;
        Random random(mix(pattern[o] ^ mix(pattern[n] + 1)));
        const Vec<Dim>& area = level.face_area[f];
        const double size = std::pow(area.norm(), 1.0 / std::max(Dim - 1, 1));
        Vec<Dim> move = random.vector<Dim>(amplitude * size);
        move -= move.dot(area) / area.squaredNorm() * area;
        level.face_centroid[f] += move;
    }
    for (std::size_t c = 0; c < level.cell_count(); ++c) {
        Random random(pattern[c]);
        const bool wall = random.uniform(0.0, 1.0) < 0.2; // the draw that decided `moved`
        if (!moved[c]) continue;
        const double h = cell_size<Dim>(level.volume[c]);
        level.centroid[c] += random.vector<Dim>(amplitude * h);
        if (wall) {
            level.wall_cell.push_back(static_cast<std::int32_t>(c));
            level.wall_component.push_back(0);
            const Vec<Dim> direction = random.vector<Dim>(1.0);
            level.wall_area.push_back(0.5 * std::pow(h, Dim - 1) * direction / direction.norm());
            level.wall_centroid.push_back(level.centroid[c] + random.vector<Dim>(0.4 * h));
        }
        level.volume[c] *= random.uniform(0.05, 1.0);
    }
}

/// uniform, jump: as built; cut_*: imitated cut cells on them; distorted: every cell of the
/// jump mesh moved.
enum class MeshKind { uniform, jump, cut_uniform, cut_jump, distorted };
constexpr std::array<MeshKind, 5> all_meshes{MeshKind::uniform, MeshKind::jump,
                                             MeshKind::cut_uniform, MeshKind::cut_jump,
                                             MeshKind::distorted};

std::string mesh_name(MeshKind kind) {
    switch (kind) {
    case MeshKind::uniform:
        return "uniform";
    case MeshKind::jump:
        return "jump";
    case MeshKind::cut_uniform:
        return "cut_uniform";
    case MeshKind::cut_jump:
        return "cut_jump";
    case MeshKind::distorted:
        return "distorted";
    }
    return "?";
}

template <int Dim> FlowLevel<Dim> make_level(MeshKind kind, int n, std::uint64_t seed = 1) {
    FlowLevel<Dim> level = kind == MeshKind::uniform || kind == MeshKind::cut_uniform
                               ? uniform_level<Dim>(n)
                               : jump_level<Dim>(n);
    if (kind == MeshKind::cut_uniform || kind == MeshKind::cut_jump)
        imitate_cut_cells<Dim>(level, 0.3, seed, false);
    if (kind == MeshKind::distorted) imitate_cut_cells<Dim>(level, 0.3, seed, true);
    return level;
}

// ---------------------------------------------------------------------------------------------
// Fields.

template <int Dim> struct LinearField {
    PrimitiveVector<Dim> base;
    PrimitiveGradient<Dim> gradient;
    PrimitiveVector<Dim> operator()(const Vec<Dim>& x) const { return base + gradient * x; }
};

template <int Dim> LinearField<Dim> linear_field() {
    LinearField<Dim> f;
    for (int k = 0; k < Dim + 2; ++k) {
        f.base[k] = 1.0 + 0.25 * k;
        for (int j = 0; j < Dim; ++j) f.gradient(k, j) = 2.0 * std::sin(1.0 + k + 3.0 * j);
    }
    return f;
}

/// A smooth field, a different sine wave per variable.
template <int Dim> PrimitiveVector<Dim> smooth_field(const Vec<Dim>& x) {
    PrimitiveVector<Dim> v;
    for (int k = 0; k < Dim + 2; ++k) {
        double phase = 0.3 * k;
        for (int j = 0; j < Dim; ++j) phase += std::numbers::pi * (1.0 + 0.4 * k + 0.3 * j) * x[j];
        v[k] = 1.0 + 0.3 * k + 0.5 * std::sin(phase);
    }
    return v;
}

template <int Dim, class Field>
std::vector<PrimitiveVector<Dim>> sample(const FlowLevel<Dim>& level, const Field& field) {
    std::vector<PrimitiveVector<Dim>> values(level.cell_count());
    for (std::size_t c = 0; c < level.cell_count(); ++c) values[c] = field(level.centroid[c]);
    return values;
}

template <int Dim>
std::vector<PrimitiveVector<Dim>> random_values(std::size_t cells, std::uint64_t seed) {
    Random random(seed);
    std::vector<PrimitiveVector<Dim>> values(cells);
    for (auto& v : values)
        for (int k = 0; k < Dim + 2; ++k) v[k] = random.uniform(0.5, 1.5);
    return values;
}

template <int Dim>
std::vector<PrimitiveGradient<Dim>> gradients_of(const LeastSquaresStencil<Dim>& stencil,
                                                 const std::vector<PrimitiveVector<Dim>>& values) {
    std::vector<PrimitiveGradient<Dim>> g(values.size());
    compute_gradients(stencil, values, g);
    return g;
}

/// The factors of `limiter` with K = k and positivity floor `floor` (none by default: most
/// tests check the limiters themselves, on fields that may be negative).
template <int Dim>
std::vector<PrimitiveVector<Dim>> limiters_of(const FlowLevel<Dim>& level,
                                              const LeastSquaresStencil<Dim>& stencil,
                                              const std::vector<PrimitiveVector<Dim>>& values,
                                              const std::vector<PrimitiveGradient<Dim>>& gradients,
                                              Limiter limiter, double k = 5.0, double floor = 0.0) {
    std::vector<PrimitiveVector<Dim>> phi(values.size());
    compute_limiters(level, stencil, values, gradients, limiter, LimiterParameters{k, floor}, phi);
    return phi;
}

/// Cells with no domain-box face and no wall piece.
template <int Dim> std::vector<bool> interior_cells(const FlowLevel<Dim>& level) {
    std::vector<bool> interior(level.cell_count(), true);
    for (const std::int32_t c : level.boundary_cell) interior[static_cast<std::size_t>(c)] = false;
    for (const std::int32_t c : level.wall_cell) interior[static_cast<std::size_t>(c)] = false;
    return interior;
}

/// The lowest and highest value of each variable over cell c and its stencil neighbours.
template <int Dim> std::pair<PrimitiveVector<Dim>, PrimitiveVector<Dim>>
neighbourhood_bounds(const LeastSquaresStencil<Dim>& stencil,
                     const std::vector<PrimitiveVector<Dim>>& values, std::size_t c) {
    PrimitiveVector<Dim> lowest = values[c], highest = values[c];
    for (const std::int32_t n : stencil.neighbours(c)) {
        lowest = lowest.cwiseMin(values[static_cast<std::size_t>(n)]);
        highest = highest.cwiseMax(values[static_cast<std::size_t>(n)]);
    }
    return {lowest, highest};
}

constexpr std::array<Limiter, 4> cell_limiters{Limiter::barth_jespersen, Limiter::minmod,
                                               Limiter::van_albada, Limiter::venkatakrishnan};

template <class T> class Reconstruction : public ::testing::Test {};
using Dimensions = ::testing::Types<std::integral_constant<int, 2>, std::integral_constant<int, 3>>;
TYPED_TEST_SUITE(Reconstruction, Dimensions);

} // namespace

// ---------------------------------------------------------------------------------------------
// Least-squares gradients.

TYPED_TEST(Reconstruction, LinearFieldsHaveExactGradientsOnEveryMesh) {
    constexpr int Dim = TypeParam::value;
    const LinearField<Dim> field = linear_field<Dim>();
    for (const MeshKind kind : all_meshes) {
        SCOPED_TRACE(mesh_name(kind));
        const FlowLevel<Dim> level = make_level<Dim>(kind, 8);
        const LeastSquaresStencil<Dim> stencil(level);
        EXPECT_EQ(stencil.first_order_count(), 0u);
        const auto values = sample<Dim>(level, field);
        const auto g = gradients_of<Dim>(stencil, values);
        double worst = 0.0;
        for (const auto& gc : g)
            worst = std::max(worst, (gc - field.gradient).cwiseAbs().maxCoeff());
        EXPECT_LT(worst, 1e-12);
        table().record(std::to_string(Dim) + "d_" + mesh_name(kind), "linear_gradient_error", 0.0,
                       worst, 1e-12);

        // The Primitive overload reads the same numbers.
        std::vector<Primitive<Dim>> states(values.size());
        for (std::size_t c = 0; c < values.size(); ++c) {
            states[c].rho = values[c][0];
            states[c].u = values[c].template segment<Dim>(1);
            states[c].p = values[c][Dim + 1];
        }
        std::vector<PrimitiveGradient<Dim>> from_states(values.size());
        compute_gradients(stencil, states, from_states);
        EXPECT_TRUE(from_states == g);
    }
}

TYPED_TEST(Reconstruction, StencilStoresTheInverseOfTheWeightedNormalMatrix) {
    constexpr int Dim = TypeParam::value;
    using Matrix = Eigen::Matrix<double, Dim, Dim>;
    const FlowLevel<Dim> uniform = uniform_level<Dim>(4);
    const LeastSquaresStencil<Dim> plain(uniform);
    for (std::size_t c = 0; c < uniform.cell_count(); ++c) {
        // sum of unit dyads: per axis, one per neighbour along that axis.
        Matrix expected = Matrix::Zero();
        for (const std::int32_t n : plain.neighbours(c)) {
            const Vec<Dim> d = uniform.centroid[static_cast<std::size_t>(n)] - uniform.centroid[c];
            expected += d * d.transpose() / d.squaredNorm();
        }
        EXPECT_LT((plain.inverse_normal_matrix(c) * expected - Matrix::Identity()).norm(), 1e-14);
    }
    // An interior cell of a uniform grid: M = 2 I, condition 1, 2 Dim neighbours.
    const std::size_t middle = [&] {
        for (std::size_t c = 0; c < uniform.cell_count(); ++c)
            if (plain.neighbours(c).size() == 2 * Dim) return c;
        return std::size_t{0};
    }();
    EXPECT_EQ(plain.neighbours(middle).size(), 2u * Dim);
    EXPECT_LT((plain.inverse_normal_matrix(middle) - 0.5 * Matrix::Identity()).norm(), 1e-15);
    EXPECT_DOUBLE_EQ(plain.condition_number(middle), 1.0);
    EXPECT_EQ(plain.point_offsets(middle).size(), 2u * Dim);

    const FlowLevel<Dim> cut = make_level<Dim>(MeshKind::distorted, 8);
    const LeastSquaresStencil<Dim> stencil(cut);
    std::size_t points = 0;
    for (std::size_t c = 0; c < cut.cell_count(); ++c) {
        Matrix normal = Matrix::Zero();
        for (const std::int32_t n : stencil.neighbours(c)) {
            const Vec<Dim> d = cut.centroid[static_cast<std::size_t>(n)] - cut.centroid[c];
            normal += d * d.transpose() / d.squaredNorm();
        }
        EXPECT_LT((stencil.inverse_normal_matrix(c) * normal - Matrix::Identity()).norm(), 1e-12);
        EXPECT_TRUE(std::is_sorted(stencil.neighbours(c).begin(), stencil.neighbours(c).end()));
        points += stencil.point_offsets(c).size();
    }
    EXPECT_EQ(points, 2 * cut.face_count() + cut.boundary_count() + cut.wall_count());

    // A wall piece of zero area is no reconstruction point.
    FlowLevel<Dim> with_empty_wall = cut;
    with_empty_wall.wall_cell.push_back(0);
    with_empty_wall.wall_component.push_back(0);
    with_empty_wall.wall_area.push_back(Vec<Dim>::Zero());
    with_empty_wall.wall_centroid.push_back(Vec<Dim>::Constant(100.0));
    EXPECT_EQ(LeastSquaresStencil<Dim>(with_empty_wall).point_offsets(0).size(),
              stencil.point_offsets(0).size());
}

/// A cell at the origin joined by one face each to cells at the given offsets.
template <int Dim> FlowLevel<Dim> star_level(const std::vector<Vec<Dim>>& offsets) {
    FlowLevel<Dim> level;
    level.volume.push_back(1.0);
    level.centroid.push_back(Vec<Dim>::Zero());
    for (const Vec<Dim>& d : offsets) {
        const auto n = static_cast<std::int32_t>(level.volume.size());
        level.volume.push_back(1.0);
        level.centroid.push_back(d);
        level.face_cells.push_back({0, n});
        level.face_area.push_back(d / d.norm());
        level.face_centroid.push_back(0.5 * d);
    }
    return level;
}

TEST(LeastSquares, DegenerateStencilsAreFlaggedAndFirstOrder) {
    const auto angle = [](double degrees) {
        const double a = degrees * std::numbers::pi / 180.0;
        return Vec2(std::cos(a), std::sin(a));
    };
    // Single neighbour; two opposite neighbours (collinear); two 2 degrees apart (condition
    // 4/theta^2 ~ 3.3e3 > 1e3); two 10 degrees apart (accepted, condition ~131).
    struct Case {
        std::vector<Vec2> offsets;
        bool first_order;
        double condition;
    };
    const double c2 = std::cos(2.0 * std::numbers::pi / 180.0);
    const double c10 = std::cos(10.0 * std::numbers::pi / 180.0);
    const std::vector<Case> cases = {
        {{Vec2(1.0, 0.0)}, true, std::numeric_limits<double>::infinity()},
        {{Vec2(1.0, 0.0), Vec2(-2.0, 0.0)}, true, std::numeric_limits<double>::infinity()},
        {{Vec2(1.0, 0.0), 0.5 * angle(2.0)}, true, (1.0 + c2) / (1.0 - c2)},
        {{Vec2(1.0, 0.0), 3.0 * angle(10.0)}, false, (1.0 + c10) / (1.0 - c10)},
    };
    const LinearField<2> field = linear_field<2>();
    for (const Case& k : cases) {
        const FlowLevel<2> level = star_level<2>(k.offsets);
        const LeastSquaresStencil<2> stencil(level);
        EXPECT_EQ(stencil.first_order(0), k.first_order);
        if (std::isinf(k.condition))
            EXPECT_TRUE(std::isinf(stencil.condition_number(0)));
        else
            EXPECT_NEAR(stencil.condition_number(0), k.condition, 1e-8 * k.condition);
        // Every leaf has a single neighbour: first order too.
        EXPECT_EQ(stencil.first_order_count(), k.offsets.size() + (k.first_order ? 1 : 0));
        const auto g = gradients_of<2>(stencil, sample<2>(level, field));
        if (k.first_order)
            EXPECT_TRUE(g[0].isZero(0.0));
        else
            EXPECT_LT((g[0] - field.gradient).cwiseAbs().maxCoeff(), 1e-12);
        for (std::size_t leaf = 1; leaf < g.size(); ++leaf) EXPECT_TRUE(g[leaf].isZero(0.0));
        // The limiter leaves a zero gradient alone.
        const auto phi =
            limiters_of<2>(level, stencil, sample<2>(level, field), g, Limiter::barth_jespersen);
        for (std::size_t leaf = 1; leaf < g.size(); ++leaf) EXPECT_TRUE(phi[leaf].isOnes(0.0));
    }
    // A cell without any neighbour.
    const FlowLevel<3> lonely = star_level<3>({});
    const LeastSquaresStencil<3> alone(lonely);
    EXPECT_TRUE(alone.first_order(0));
    EXPECT_EQ(alone.first_order_count(), 1u);
}

TYPED_TEST(Reconstruction, CellsCutOffByWallsAreFirstOrderTheRestExact) {
    constexpr int Dim = TypeParam::value;
    // A uniform grid where one interior cell keeps a single face (a tiny cut cell) and another
    // keeps only the faces along x (a one-cell channel: collinear neighbours).
    FlowLevel<Dim> level = uniform_level<Dim>(6);
    const auto cell_at = [&](double x) {
        Vec<Dim> at = Vec<Dim>::Constant(2.5 / 6.0);
        at[0] = x;
        for (std::size_t c = 0; c < level.cell_count(); ++c)
            if ((level.centroid[c] - at).norm() < 1e-12) return static_cast<std::int32_t>(c);
        return std::int32_t{-1};
    };
    // (Not next to the box side: the cell there would keep only neighbours in one plane and be
    // first order too.)
    const std::int32_t tiny = cell_at(2.5 / 6.0);
    const std::int32_t channel = cell_at(4.5 / 6.0);
    ASSERT_GE(tiny, 0);
    ASSERT_GE(channel, 0);
    FlowLevel<Dim> cut = level;
    cut.face_cells.clear();
    cut.face_area.clear();
    cut.face_centroid.clear();
    bool kept_tiny_face = false;
    for (std::size_t f = 0; f < level.face_count(); ++f) {
        const auto [o, n] = level.face_cells[f];
        if (o == tiny || n == tiny) {
            if (kept_tiny_face) continue;
            kept_tiny_face = true;
        }
        if ((o == channel || n == channel) && level.face_area[f][0] == 0.0) continue;
        cut.face_cells.push_back(level.face_cells[f]);
        cut.face_area.push_back(level.face_area[f]);
        cut.face_centroid.push_back(level.face_centroid[f]);
    }
    const LeastSquaresStencil<Dim> stencil(cut);
    EXPECT_EQ(stencil.first_order_count(), 2u);
    EXPECT_TRUE(stencil.first_order(static_cast<std::size_t>(tiny)));
    EXPECT_TRUE(stencil.first_order(static_cast<std::size_t>(channel)));
    const LinearField<Dim> field = linear_field<Dim>();
    const auto g = gradients_of<Dim>(stencil, sample<Dim>(cut, field));
    for (std::size_t c = 0; c < cut.cell_count(); ++c) {
        if (stencil.first_order(c))
            EXPECT_TRUE(g[c].isZero(0.0));
        else
            EXPECT_LT((g[c] - field.gradient).cwiseAbs().maxCoeff(), 1e-12) << "cell " << c;
    }
}

TYPED_TEST(Reconstruction, ReconstructionAtFacesIsSecondOrder) {
    constexpr int Dim = TypeParam::value;
    // Multiples of 16, so the refined island and the box sides fall on the same place in the
    // period-4 pattern of the imitated cut cells at every size.
    const std::vector<int> sizes =
        Dim == 2 ? std::vector<int>{16, 32, 64, 128} : std::vector<int>{16, 32, 48};
    for (const MeshKind kind : all_meshes) {
        SCOPED_TRACE(mesh_name(kind));
        std::vector<double> max_error, rms_error;
        for (const int n : sizes) {
            const FlowLevel<Dim> level = make_level<Dim>(kind, n);
            const LeastSquaresStencil<Dim> stencil(level);
            ASSERT_EQ(stencil.first_order_count(), 0u);
            const auto values = sample<Dim>(level, smooth_field<Dim>);
            const auto g = gradients_of<Dim>(stencil, values);
            double worst = 0.0, sum = 0.0;
            std::size_t count = 0;
            // Every point the solver reconstructs at: both sides of interior faces, box faces,
            // walls.
            for (std::size_t c = 0; c < level.cell_count(); ++c)
                for (const Vec<Dim>& r : stencil.point_offsets(c)) {
                    const PrimitiveVector<Dim> error =
                        values[c] + g[c] * r - smooth_field<Dim>(level.centroid[c] + r);
                    worst = std::max(worst, error.cwiseAbs().maxCoeff());
                    sum += error.squaredNorm();
                    count += Dim + 2;
                }
            max_error.push_back(worst);
            rms_error.push_back(std::sqrt(sum / static_cast<double>(count)));
        }
        const std::size_t last = sizes.size() - 1;
        const double ratio = static_cast<double>(sizes[last]) / sizes[last - 1];
        const double max_order = std::log(max_error[last - 1] / max_error[last]) / std::log(ratio);
        const double rms_order = std::log(rms_error[last - 1] / rms_error[last]) / std::log(ratio);
        const std::string name = std::to_string(Dim) + "d_" + mesh_name(kind);
        std::string history;
        for (std::size_t i = 0; i < sizes.size(); ++i)
            history += " n=" + std::to_string(sizes[i]) + ": max " + std::to_string(max_error[i]) +
                       " rms " + std::to_string(rms_error[i]);
        SCOPED_TRACE(history);
        // Max norm over every reconstruction point: 2 +- 0.1 (so >= 1.9); the rms, which the
        // boundary layer of one-sided stencils lifts a little above 2 before the asymptote,
        // 2 +- 0.2.
        EXPECT_TRUE(table().record(name, "face_error_order_max", 2.0, max_order, 0.1)) << max_order;
        EXPECT_TRUE(table().record(name, "face_error_order_rms", 2.0, rms_order, 0.2)) << rms_order;
        std::printf("[order] %s: max-norm %.3f, rms %.3f;%s\n", name.c_str(), max_order, rms_order,
                    history.c_str());
    }
}

TYPED_TEST(Reconstruction, ParallelGradientsAndLimitersEqualSerialAndAFaceLoop) {
    constexpr int Dim = TypeParam::value;
    const FlowLevel<Dim> level = make_level<Dim>(MeshKind::distorted, Dim == 2 ? 128 : 24);
    const LeastSquaresStencil<Dim> stencil(level);
    const auto values = random_values<Dim>(level.cell_count(), 7);
    std::vector<PrimitiveGradient<Dim>> serial, parallel;
    std::vector<PrimitiveVector<Dim>> phi_serial, phi_parallel;
    tbb::task_arena one_thread(1);
    one_thread.execute([&] {
        serial = gradients_of<Dim>(stencil, values);
        phi_serial = limiters_of<Dim>(level, stencil, values, serial, Limiter::venkatakrishnan);
    });
    parallel = gradients_of<Dim>(stencil, values);
    phi_parallel = limiters_of<Dim>(level, stencil, values, parallel, Limiter::venkatakrishnan);
    EXPECT_TRUE(serial == parallel); // bit for bit
    EXPECT_TRUE(phi_serial == phi_parallel);

    // The textbook face loop: each face adds to both its cells' normal matrix and right side.
    using Matrix = Eigen::Matrix<double, Dim, Dim>;
    std::vector<Matrix> normal(level.cell_count(), Matrix::Zero());
    std::vector<PrimitiveGradient<Dim>> rhs(level.cell_count(), PrimitiveGradient<Dim>::Zero());
    for (const auto& [o, n] : level.face_cells) {
        const auto a = static_cast<std::size_t>(o), b = static_cast<std::size_t>(n);
        const Vec<Dim> d = level.centroid[b] - level.centroid[a];
        const double w = 1.0 / d.squaredNorm();
        normal[a] += w * d * d.transpose();
        normal[b] += w * d * d.transpose();
        rhs[a] += w * (values[b] - values[a]) * d.transpose();
        rhs[b] += w * (values[a] - values[b]) * (-d).transpose();
    }
    double worst = 0.0;
    for (std::size_t c = 0; c < level.cell_count(); ++c) {
        const PrimitiveGradient<Dim> reference = rhs[c] * normal[c].inverse();
        worst = std::max(worst, (reference - parallel[c]).cwiseAbs().maxCoeff() /
                                    (1.0 + reference.cwiseAbs().maxCoeff()));
    }
    EXPECT_LT(worst, 1e-12);
}

TEST(LeastSquares, RejectsInconsistentInput) {
    FlowLevel<2> level = uniform_level<2>(3);
    EXPECT_THROW(LeastSquaresStencil<2>(level, LeastSquaresOptions{1.0}), std::invalid_argument);
    const LeastSquaresStencil<2> stencil(level);
    std::vector<PrimitiveVector<2>> values(level.cell_count(), PrimitiveVector<2>::Ones());
    std::vector<PrimitiveGradient<2>> g(level.cell_count() - 1);
    EXPECT_THROW(compute_gradients(stencil, values, g), std::invalid_argument);
    g.resize(level.cell_count());
    std::vector<PrimitiveVector<2>> phi(level.cell_count());
    EXPECT_THROW(compute_limiters(level, stencil, values, g, Limiter::venkatakrishnan,
                                  LimiterParameters{-1.0}, phi),
                 std::invalid_argument);
    level.face_cells[0][1] = 99;
    EXPECT_THROW(LeastSquaresStencil<2>{level}, std::invalid_argument);
    level.face_cells[0][1] = level.face_cells[0][0];
    EXPECT_THROW(LeastSquaresStencil<2>{level}, std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------
// Limiters.

TEST(Limiters, NamesRoundTripAndUnknownNamesAreRefused) {
    for (const Limiter l : {Limiter::none, Limiter::venkatakrishnan, Limiter::van_albada,
                            Limiter::barth_jespersen, Limiter::minmod})
        EXPECT_EQ(parse_limiter(limiter_name(l)), l);
    EXPECT_EQ(parse_limiter("barth_jespersen"), Limiter::barth_jespersen);
    try {
        parse_limiter("superbee");
        FAIL() << "no exception";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("superbee"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("venkatakrishnan"), std::string::npos);
    }
}

TEST(Limiters, PointFactorsFollowTheirDefinitions) {
    // y = allowed / extrapolated.
    for (const Limiter l : cell_limiters) {
        EXPECT_EQ(point_limiter(l, 2.0, 1.0, 0.0), 1.0);      // y = 2
        EXPECT_EQ(point_limiter(l, 5.0, 1.0, 0.0), 1.0);      // y > 2
        EXPECT_EQ(point_limiter(l, 1.0, 0.0, 0.0), 1.0);      // nothing extrapolated
        EXPECT_EQ(point_limiter(l, 0.0, 0.0, 0.0), 1.0);      // nothing at all
        EXPECT_EQ(point_limiter(l, 0.0, 1.0, 0.0), 0.0);      // extremum
        EXPECT_EQ(point_limiter(l, 1e-300, 1e300, 0.0), 0.0); // no overflow, no underflow trap
        for (double y = 0.05; y < 2.0; y += 0.05) {
            const double phi = point_limiter(l, y, 1.0, 0.0);
            EXPECT_GE(phi, 0.0);
            EXPECT_LE(phi, 1.0);
            EXPECT_LE(phi, y + 1e-15) << "monotone: the point stays within the neighbourhood";
            // scale invariance (eps = 0)
            EXPECT_NEAR(point_limiter(l, 1e-3 * y, 1e-3, 0.0), phi, 1e-15);
        }
    }
    EXPECT_EQ(point_limiter(Limiter::barth_jespersen, 0.5, 1.0, 0.0), 0.5);
    EXPECT_EQ(point_limiter(Limiter::barth_jespersen, 1.5, 1.0, 0.0), 1.0);
    EXPECT_EQ(point_limiter(Limiter::minmod, 1.5, 1.0, 0.0), 0.75);
    EXPECT_DOUBLE_EQ(point_limiter(Limiter::van_albada, 1.0, 1.0, 0.0), (0.25 + 0.5) / 1.25);
    EXPECT_DOUBLE_EQ(point_limiter(Limiter::venkatakrishnan, 1.0, 1.0, 0.0), 3.0 / 4.0);
    // eps^2 lifts Venkatakrishnan's factor toward 1 where the increments are small.
    EXPECT_DOUBLE_EQ(point_limiter(Limiter::venkatakrishnan, 0.0, 1.0, 1.0), 1.0 / 3.0);
    EXPECT_GT(point_limiter(Limiter::venkatakrishnan, 1e-3, 1e-3, 0.03), 0.99);
    EXPECT_EQ(point_limiter(Limiter::none, 0.0, 1.0, 0.0), 1.0);
    // Venkatakrishnan's function is monotone increasing in y (differentiable limiter).
    double previous = 0.0;
    for (double y = 0.0; y < 2.0; y += 0.01) {
        const double phi = point_limiter(Limiter::venkatakrishnan, y, 1.0, 0.1);
        EXPECT_GE(phi, previous);
        previous = phi;
    }
}

// What the cell factors rely on (limiters.cpp): for a fixed allowed |d1| (and eps), a larger
// extrapolated |d2| never gets a larger factor.
TEST(Limiters, PointFactorsDoNotGrowWithTheIncrement) {
    for (const Limiter l : cell_limiters)
        for (const double allowed : {0.0, 1e-3, 0.3, 1.0})
            for (const double eps : {0.0, 1e-3, 0.1, 1.0}) {
                double previous = 1.0;
                for (double d2 = 0.0; d2 < 20.0; d2 += 1e-3) {
                    const double phi = point_limiter(l, allowed, d2, eps);
                    ASSERT_LE(phi, previous) << limiter_name(l) << " allowed " << allowed << " eps "
                                             << eps << " d2 " << d2;
                    previous = phi;
                }
            }
}

TEST(Limiters, VanAlbadaIncrementIsASymmetricTvdAverage) {
    EXPECT_EQ(van_albada_increment(1.0, -1.0), 0.0);
    EXPECT_EQ(van_albada_increment(0.0, 1.0), 0.0);
    EXPECT_EQ(van_albada_increment(0.0, 0.0), 0.0);
    for (double a = -2.0; a <= 2.0; a += 0.125)
        for (double b = -2.0; b <= 2.0; b += 0.125) {
            const double d = van_albada_increment(a, b);
            EXPECT_DOUBLE_EQ(d, van_albada_increment(b, a));
            EXPECT_DOUBLE_EQ(-d, van_albada_increment(-a, -b));
            if (a * b > 0.0) {
                EXPECT_GE(std::abs(d), std::min(std::abs(a), std::abs(b)) - 1e-15);
                EXPECT_LE(std::abs(d), 2.0 * std::min(std::abs(a), std::abs(b)) + 1e-15);
                EXPECT_GT(d * a, 0.0);
            }
        }
    EXPECT_DOUBLE_EQ(van_albada_increment(0.3, 0.3), 0.3);
    EXPECT_DOUBLE_EQ(van_albada_increment(0.3, 0.3, 1.0), 0.3);
    // With eps2 the small increments blend to their mean.
    EXPECT_NEAR(van_albada_increment(1e-4, 3e-4, 1.0), 2e-4, 1e-10);

    // Face loop on a uniform grid, linear field: delta_central = delta_extrapolated, so the
    // face values are exact from both sides; next to a jump they stay between the two cells.
    const FlowLevel<2> level = uniform_level<2>(8);
    const LeastSquaresStencil<2> stencil(level);
    const LinearField<2> field = linear_field<2>();
    auto values = sample<2>(level, field);
    for (int pass = 0; pass < 2; ++pass) {
        const auto g = gradients_of<2>(stencil, values);
        for (std::size_t f = 0; f < level.face_count(); ++f) {
            const auto [o, n] = level.face_cells[f];
            for (const auto& [c, other] : {std::pair{o, n}, std::pair{n, o}}) {
                const auto i = static_cast<std::size_t>(c), j = static_cast<std::size_t>(other);
                const Vec2 r = level.face_centroid[f] - level.centroid[i];
                const Vec2 d = level.centroid[j] - level.centroid[i];
                const double t = r.dot(d) / d.squaredNorm();
                const PrimitiveVector<2> extrapolated = g[i] * r;
                for (int k = 0; k < 4; ++k) {
                    const double face =
                        values[i][k] +
                        van_albada_increment(extrapolated[k], t * (values[j][k] - values[i][k]));
                    if (pass == 0) {
                        EXPECT_NEAR(face, field(level.face_centroid[f])[k], 1e-12);
                    } else {
                        EXPECT_GE(face, std::min(values[i][k], values[j][k]) - 1e-14);
                        EXPECT_LE(face, std::max(values[i][k], values[j][k]) + 1e-14);
                    }
                }
            }
        }
        values = random_values<2>(level.cell_count(), 3); // second pass: rough data
    }
}

TYPED_TEST(Reconstruction, LinearFieldsAreNotLimitedAwayFromTheBoundary) {
    // Cells touching the box or a wall are left out: with no ghost value a boundary point
    // looks like an extremum. What holds:
    // - uniform grid: phi = 1 from every limiter (the neighbour is twice as far as the face);
    // - 2:1 jump: phi = 1 from Barth-Jespersen, since every face centroid lies inside the
    //   convex hull of the cell's and its neighbours' centroids; minmod and van Albada assume
    //   the uniform ratio 2 and limit a little there (figures recorded, not asserted);
    // - imitated cut cells, distorted cells: face points may leave that hull, so only
    //   Venkatakrishnan keeps phi ~ 1, for a gentle field: eps^2 / d2^2 ~ K^3 h / |G|^2 >> 1
    //   (K = 5, h = 1/16 and 1/32, |G| <= 0.125 per variable and unit length). The asserted
    //   bound is 0.99 where cells without walls are whole Cartesian cells (as on a real cut-cell
    //   mesh), 0.85 on the distorted mesh where every centroid is moved.
    constexpr int Dim = TypeParam::value;
    LinearField<Dim> field = linear_field<Dim>();
    for (const double scale : {1.0, 1.0 / 16.0}) {
        field.gradient *= scale;
        for (const MeshKind kind : all_meshes) {
            SCOPED_TRACE(mesh_name(kind));
            const FlowLevel<Dim> level = make_level<Dim>(kind, 16);
            const LeastSquaresStencil<Dim> stencil(level);
            const auto values = sample<Dim>(level, field);
            const auto g = gradients_of<Dim>(stencil, values);
            const auto interior = interior_cells<Dim>(level);
            for (const Limiter l : cell_limiters) {
                const auto phi = limiters_of<Dim>(level, stencil, values, g, l, 5.0);
                double lowest = 1.0;
                for (std::size_t c = 0; c < level.cell_count(); ++c)
                    if (interior[c]) lowest = std::min(lowest, phi[c].minCoeff());
                const std::string name = std::to_string(Dim) + "d_" + mesh_name(kind);
                const std::string quantity = "linear_min_phi_" + std::string(limiter_name(l)) +
                                             (scale < 1.0 ? "_gentle" : "_steep");
                std::printf("[linear] %s %s: %.6f\n", name.c_str(), quantity.c_str(), lowest);
                const bool exact = kind == MeshKind::uniform ||
                                   (kind == MeshKind::jump && l == Limiter::barth_jespersen);
                if (exact) {
                    EXPECT_GE(lowest, 1.0 - 1e-12) << quantity;
                    table().record(name, quantity, 1.0, lowest, 1e-12);
                } else if (l == Limiter::venkatakrishnan && scale < 1.0) {
                    const double bound = kind == MeshKind::distorted ? 0.85 : 0.99;
                    EXPECT_GT(lowest, bound) << quantity;
                    table().record(name, quantity, 1.0, lowest, 1.0 - bound);
                } else {
                    table().record(name, quantity, 1.0, lowest, 1.0); // a figure, not a check
                }
            }
            const auto none = limiters_of<Dim>(level, stencil, values, g, Limiter::none);
            for (const auto& p : none) EXPECT_TRUE(p.isOnes(0.0));
        }
    }
}

TYPED_TEST(Reconstruction, LocalExtremaAreFirstOrder) {
    constexpr int Dim = TypeParam::value;
    const LinearField<Dim> field = linear_field<Dim>();
    for (const MeshKind kind : all_meshes) {
        SCOPED_TRACE(mesh_name(kind));
        const FlowLevel<Dim> level = make_level<Dim>(kind, 8);
        const LeastSquaresStencil<Dim> stencil(level);
        const auto interior = interior_cells<Dim>(level);
        std::size_t peak = 0;
        while (!interior[peak] || stencil.neighbours(peak).size() < 2 * Dim) ++peak;
        for (const double sign : {1.0, -1.0}) {
            auto values = sample<Dim>(level, field);
            values[peak] += sign * PrimitiveVector<Dim>::Constant(10.0); // a local max / min
            const auto g = gradients_of<Dim>(stencil, values);
            ASSERT_GT(g[peak].cwiseAbs().minCoeff(), 0.0); // a real gradient to limit
            for (const Limiter l : {Limiter::barth_jespersen, Limiter::minmod, Limiter::van_albada})
                EXPECT_TRUE(limiters_of<Dim>(level, stencil, values, g, l)[peak].isZero(0.0))
                    << limiter_name(l);
            EXPECT_TRUE(
                limiters_of<Dim>(level, stencil, values, g, Limiter::venkatakrishnan, 0.0)[peak]
                    .isZero(0.0));
            // With K > 0 Venkatakrishnan lets eps^2 / (2 d2^2 + eps^2) through: small for a
            // small K (K = 5 on this coarse grid, h = 1/8, leaves this extremum nearly
            // unlimited: eps^2 = (K h)^3 ~ 0.24 is far above d2^2).
            const auto venkat =
                limiters_of<Dim>(level, stencil, values, g, Limiter::venkatakrishnan, 0.5);
            std::printf("[extremum] %dd %s: Venkatakrishnan K=0.5 phi max %.4f\n", Dim,
                        mesh_name(kind).c_str(), venkat[peak].maxCoeff());
            EXPECT_LT(venkat[peak].maxCoeff(), 0.2);
        }
    }
}

TYPED_TEST(Reconstruction, BarthJespersenMinmodAndVanAlbadaAreMonotone) {
    constexpr int Dim = TypeParam::value;
    for (const MeshKind kind : all_meshes) {
        SCOPED_TRACE(mesh_name(kind));
        const FlowLevel<Dim> level = make_level<Dim>(kind, 8);
        const LeastSquaresStencil<Dim> stencil(level);
        const auto values = random_values<Dim>(level.cell_count(), 11);
        const auto g = gradients_of<Dim>(stencil, values);
        for (const Limiter l : cell_limiters) {
            // Venkatakrishnan only in its eps = 0 form, where it is monotone too.
            const auto phi = limiters_of<Dim>(level, stencil, values, g, l, 0.0);
            const double share = l == Limiter::minmod ? 0.5 : 1.0;
            std::size_t limited = 0;
            for (std::size_t c = 0; c < level.cell_count(); ++c) {
                const auto [lowest, highest] = neighbourhood_bounds<Dim>(stencil, values, c);
                limited += (phi[c].array() < 1.0).count();
                EXPECT_TRUE((phi[c].array() >= 0.0).all() && (phi[c].array() <= 1.0).all());
                for (const Vec<Dim>& r : stencil.point_offsets(c)) {
                    const PrimitiveVector<Dim> v = reconstruct<Dim>(values[c], g[c], phi[c], r);
                    for (int k = 0; k < Dim + 2; ++k) {
                        EXPECT_LE(v[k], values[c][k] + share * (highest[k] - values[c][k]) + 1e-14)
                            << limiter_name(l);
                        EXPECT_GE(v[k], values[c][k] - share * (values[c][k] - lowest[k]) - 1e-14)
                            << limiter_name(l);
                    }
                }
            }
            EXPECT_GT(limited, level.cell_count()); // rough data: the test is not vacuous
        }
    }
}

/// The factors by their definition: the minimum over every reconstruction point of the point
/// factor (compute_limiters takes it at the largest increment of each sign instead).
TYPED_TEST(Reconstruction, CellFactorsAreTheMinimumOverThePoints) {
    constexpr int Dim = TypeParam::value;
    for (const MeshKind kind : all_meshes) {
        SCOPED_TRACE(mesh_name(kind));
        const FlowLevel<Dim> level = make_level<Dim>(kind, 8);
        const LeastSquaresStencil<Dim> stencil(level);
        const auto values = random_values<Dim>(level.cell_count(), 13);
        const auto g = gradients_of<Dim>(stencil, values);
        for (const Limiter l : cell_limiters) {
            const double k = 0.5; // eps^2 = (K h)^3 of the order of the increments
            const auto phi = limiters_of<Dim>(level, stencil, values, g, l, k);
            for (std::size_t c = 0; c < level.cell_count(); ++c) {
                const auto [lowest, highest] = neighbourhood_bounds<Dim>(stencil, values, c);
                double h = 0.0;
                for (const std::int32_t n : stencil.neighbours(c))
                    h = std::max(
                        h,
                        (level.centroid[static_cast<std::size_t>(n)] - level.centroid[c]).norm());
                const double eps = l == Limiter::venkatakrishnan ? std::pow(k * h, 1.5) : 0.0;
                PrimitiveVector<Dim> expected = PrimitiveVector<Dim>::Ones();
                for (const Vec<Dim>& r : stencil.point_offsets(c)) {
                    const PrimitiveVector<Dim> d2 = g[c] * r;
                    for (int v = 0; v < Dim + 2; ++v) {
                        if (d2[v] == 0.0) continue;
                        const double allowed =
                            d2[v] > 0.0 ? highest[v] - values[c][v] : values[c][v] - lowest[v];
                        expected[v] =
                            std::min(expected[v], point_limiter(l, allowed, std::abs(d2[v]), eps));
                    }
                }
                ASSERT_LT((phi[c] - expected).cwiseAbs().maxCoeff(), 1e-14)
                    << limiter_name(l) << " cell " << c;
            }
        }
    }
}

// The positivity floor: with f = 0.5, density and pressure reconstructed at every point of
// every cell stay >= f times the cell's value, on fields varying 40-fold between neighbours;
// their factors only fall (the floor never relaxes a limiter), the velocity's do not move,
// and where the floor-free reconstruction already stays above f v_c nothing changes.
TYPED_TEST(Reconstruction, PositivityFloorKeepsDensityAndPressureAboveTheFraction) {
    constexpr int Dim = TypeParam::value;
    const double floor = 0.5;
    for (const MeshKind kind : all_meshes) {
        SCOPED_TRACE(mesh_name(kind));
        const FlowLevel<Dim> level = make_level<Dim>(kind, 8);
        const LeastSquaresStencil<Dim> stencil(level);
        auto values = random_values<Dim>(level.cell_count(), 29);
        for (auto& v : values) v = v.cwiseProduct(v).cwiseProduct(v).cwiseProduct(v); // 0.06..5
        const auto g = gradients_of<Dim>(stencil, values);
        std::size_t floored = 0;
        for (const Limiter l : cell_limiters) {
            const auto free = limiters_of<Dim>(level, stencil, values, g, l, 5.0, 0.0);
            const auto phi = limiters_of<Dim>(level, stencil, values, g, l, 5.0, floor);
            for (std::size_t c = 0; c < level.cell_count(); ++c) {
                bool free_is_above = true;
                for (const int v : {0, Dim + 1}) {
                    for (const Vec<Dim>& r : stencil.point_offsets(c)) {
                        const double increment = (g[c] * r)[v];
                        ASSERT_GE(values[c][v] + phi[c][v] * increment,
                                  floor * values[c][v] * (1.0 - 1e-12))
                            << limiter_name(l) << " cell " << c << " variable " << v;
                        free_is_above = free_is_above && values[c][v] + free[c][v] * increment >=
                                                             floor * values[c][v];
                    }
                    ASSERT_LE(phi[c][v], free[c][v]) << limiter_name(l) << " cell " << c;
                }
                for (int v = 1; v <= Dim; ++v) ASSERT_EQ(phi[c][v], free[c][v]);
                if (free_is_above)
                    ASSERT_EQ(phi[c], free[c]) << limiter_name(l) << " cell " << c;
                else
                    ++floored;
            }
        }
        EXPECT_GT(floored, 0u) << "the fields must make the floor act somewhere";
    }
}

TYPED_TEST(Reconstruction, LimitersAreSymmetric) {
    constexpr int Dim = TypeParam::value;
    for (const MeshKind kind : {MeshKind::uniform, MeshKind::jump}) {
        SCOPED_TRACE(mesh_name(kind));
        // Mirror x -> 1 - x maps these meshes onto themselves; the mirrored data must give
        // mirrored gradients and the same factors.
        const FlowLevel<Dim> level = make_level<Dim>(kind, 8);
        const LeastSquaresStencil<Dim> stencil(level);
        std::map<std::array<long, Dim>, std::size_t> by_position;
        const auto key = [](Vec<Dim> x) {
            std::array<long, Dim> k;
            for (int d = 0; d < Dim; ++d) k[d] = std::lround(x[d] * 1024.0);
            return k;
        };
        for (std::size_t c = 0; c < level.cell_count(); ++c)
            by_position[key(level.centroid[c])] = c;
        std::vector<std::size_t> mirror(level.cell_count());
        for (std::size_t c = 0; c < level.cell_count(); ++c) {
            Vec<Dim> x = level.centroid[c];
            x[0] = 1.0 - x[0];
            mirror[c] = by_position.at(key(x));
        }
        const auto values = random_values<Dim>(level.cell_count(), 5);
        std::vector<PrimitiveVector<Dim>> mirrored(values.size()), negated(values.size()),
            affine(values.size());
        for (std::size_t c = 0; c < values.size(); ++c) {
            mirrored[mirror[c]] = values[c];
            negated[c] = -values[c];
            affine[c] = 3.0 * values[c] + PrimitiveVector<Dim>::Constant(7.0);
        }
        const auto g = gradients_of<Dim>(stencil, values);
        const auto gm = gradients_of<Dim>(stencil, mirrored);
        const auto gn = gradients_of<Dim>(stencil, negated);
        const auto ga = gradients_of<Dim>(stencil, affine);
        Eigen::Matrix<double, Dim, Dim> reflection = Eigen::Matrix<double, Dim, Dim>::Identity();
        reflection(0, 0) = -1.0;
        for (std::size_t c = 0; c < values.size(); ++c)
            EXPECT_LT((gm[mirror[c]] - g[c] * reflection).cwiseAbs().maxCoeff(), 1e-12);
        for (const Limiter l : cell_limiters) {
            const auto phi = limiters_of<Dim>(level, stencil, values, g, l);
            const auto pm = limiters_of<Dim>(level, stencil, mirrored, gm, l);
            const auto pn = limiters_of<Dim>(level, stencil, negated, gn, l);
            const auto pa = limiters_of<Dim>(level, stencil, affine, ga, l, 0.0);
            const auto p0 = limiters_of<Dim>(level, stencil, values, g, l, 0.0);
            for (std::size_t c = 0; c < values.size(); ++c) {
                EXPECT_LT((pm[mirror[c]] - phi[c]).cwiseAbs().maxCoeff(), 1e-12) << limiter_name(l);
                EXPECT_LT((pn[c] - phi[c]).cwiseAbs().maxCoeff(), 1e-12) << limiter_name(l);
                EXPECT_LT((pa[c] - p0[c]).cwiseAbs().maxCoeff(), 1e-12) << limiter_name(l);
            }
        }
    }
}

TEST(Limiters, MinmodReproducesTheClassicSlopeIn1D) {
    // A field varying along x only, on a uniform 2D grid: the limited x-slope of an interior
    // cell is minmod(v_c - v_left, v_right - v_c) / h.
    const int n = 8;
    const FlowLevel<2> level = uniform_level<2>(n);
    const LeastSquaresStencil<2> stencil(level);
    const auto profile = [](double x) { return std::exp(3.0 * x) + (x > 0.5 ? 1.0 : 0.0); };
    std::vector<PrimitiveVector<2>> values(level.cell_count());
    for (std::size_t c = 0; c < values.size(); ++c)
        values[c] = PrimitiveVector<2>::Constant(profile(level.centroid[c][0]));
    const auto g = gradients_of<2>(stencil, values);
    const auto phi = limiters_of<2>(level, stencil, values, g, Limiter::minmod);
    const double h = 1.0 / n;
    for (std::size_t c = 0; c < values.size(); ++c) {
        const double x = level.centroid[c][0];
        if (x < h || x > 1.0 - h) continue;
        const double left = profile(x) - profile(x - h), right = profile(x + h) - profile(x);
        const double minmod =
            left * right <= 0.0 ? 0.0 : (std::abs(left) < std::abs(right) ? left : right);
        EXPECT_NEAR(phi[c][0] * g[c](0, 0), minmod / h, 1e-12) << "x = " << x;
        EXPECT_NEAR(g[c](0, 1), 0.0, 1e-12);
    }
}
