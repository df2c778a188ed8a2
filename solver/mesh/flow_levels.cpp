#include "solver/mesh/flow_levels.hpp"

#include "solver/mesh/small_cell_merging.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <stdexcept>
#include <type_traits>
#include <utility>

namespace cartwheel {

namespace {

template <int Dim> Vec<Dim> to_vec(const Coords<Dim>& c) {
    Vec<Dim> v;
    for (int d = 0; d < Dim; ++d) v[d] = c[d];
    return v;
}

template <int Dim> FlowLevel<Dim> fine_level(const CartesianMesh<Dim>& mesh) {
    FlowLevel<Dim> level;
    const std::size_t n = mesh.cell_count();
    level.volume = mesh.volume;
    level.centroid.resize(n);
    for (std::size_t i = 0; i < n; ++i) level.centroid[i] = to_vec<Dim>(mesh.centroid[i]);
    level.refinement_level = mesh.level;

    std::size_t boundary = 0;
    for (const auto& fc : mesh.face_cells) boundary += fc[1] < 0;
    level.face_cells.reserve(mesh.face_count() - boundary);
    level.face_area.reserve(mesh.face_count() - boundary);
    level.face_centroid.reserve(mesh.face_count() - boundary);
    level.boundary_cell.reserve(boundary);
    for (std::size_t f = 0; f < mesh.face_count(); ++f) {
        const int axis = mesh.face_axis[f];
        Vec<Dim> area = Vec<Dim>::Zero();
        area[axis] = mesh.face_area[f];
        const Vec<Dim> centre = to_vec<Dim>(mesh.face_centroid[f]);
        const auto [owner, neighbour] = mesh.face_cells[f];
        if (neighbour >= 0) {
            level.face_cells.push_back({owner, neighbour});
            level.face_area.push_back(area);
            level.face_centroid.push_back(centre);
            level.face_moment.push_back(area_moment<Dim>(centre, area));
        } else {
            const int side = -1 - neighbour; // 2 axis + side
            level.boundary_cell.push_back(owner);
            level.boundary_side.push_back(static_cast<std::uint8_t>(side));
            level.boundary_area.push_back(side % 2 == 0 ? Vec<Dim>(-area) : area);
            level.boundary_centroid.push_back(centre);
            level.boundary_moment.push_back(area_moment<Dim>(centre, level.boundary_area.back()));
        }
    }
    level.wall_cell = mesh.wall_cell;
    level.wall_component = mesh.wall_component;
    level.wall_area.resize(mesh.wall_count());
    level.wall_centroid.resize(mesh.wall_count());
    level.wall_moment.resize(mesh.wall_count());
    for (std::size_t w = 0; w < mesh.wall_count(); ++w) {
        level.wall_area[w] = to_vec<Dim>(mesh.wall_area[w]);
        level.wall_centroid[w] = to_vec<Dim>(mesh.wall_centroid[w]);
        level.wall_moment[w] = area_moment<Dim>(level.wall_centroid[w], level.wall_area[w]);
    }
    return level;
}

/// Pieces (area vector, centroid) gathered by an integer key; sorted so the result does not
/// depend on the order of the fine pieces' enumeration beyond their fine order.
template <int Dim> struct Gathered {
    std::uint64_t key;
    Vec<Dim> area;
    Vec<Dim> weighted_centroid; ///< centroid x |area|
    double weight;              ///< |area|
    AreaMoment<Dim> moment;     ///< summed exactly (the swept volume of a rotation is linear in it)
};

template <int Dim> std::vector<Gathered<Dim>> gather(std::vector<Gathered<Dim>> pieces) {
    std::stable_sort(pieces.begin(), pieces.end(),
                     [](const auto& a, const auto& b) { return a.key < b.key; });
    std::vector<Gathered<Dim>> out;
    for (const auto& p : pieces) {
        if (!out.empty() && out.back().key == p.key) {
            out.back().area += p.area;
            out.back().weighted_centroid += p.weighted_centroid;
            out.back().weight += p.weight;
            out.back().moment += p.moment;
        } else {
            out.push_back(p);
        }
    }
    return out;
}

std::uint64_t pair_key(std::uint32_t a, std::uint32_t b) {
    return (static_cast<std::uint64_t>(a) << 32) | b;
}

template <int Dim> FlowLevel<Dim> coarse_level(const FlowLevel<Dim>& fine,
                                               const std::vector<std::int32_t>& parent,
                                               const std::vector<double>& coarse_volume) {
    FlowLevel<Dim> level;
    const std::size_t n = coarse_volume.size();
    level.volume = coarse_volume;
    level.centroid.assign(n, Vec<Dim>::Zero());
    level.refinement_level.assign(n, 255);
    for (std::size_t i = 0; i < fine.cell_count(); ++i) {
        const auto p = static_cast<std::size_t>(parent[i]);
        level.centroid[p] += fine.volume[i] * fine.centroid[i];
        const int child_level = fine.refinement_level[i];
        level.refinement_level[p] = static_cast<std::uint8_t>(
            std::min<int>(level.refinement_level[p], std::max(child_level - 1, 0)));
    }
    for (std::size_t p = 0; p < n; ++p) level.centroid[p] /= level.volume[p];

    // Interior faces: by (lower coarse cell, higher coarse cell), area oriented low -> high.
    std::vector<Gathered<Dim>> faces;
    faces.reserve(fine.face_count() / 2);
    for (std::size_t f = 0; f < fine.face_count(); ++f) {
        auto a =
            static_cast<std::uint32_t>(parent[static_cast<std::size_t>(fine.face_cells[f][0])]);
        auto b =
            static_cast<std::uint32_t>(parent[static_cast<std::size_t>(fine.face_cells[f][1])]);
        if (a == b) continue;
        Vec<Dim> area = fine.face_area[f];
        AreaMoment<Dim> moment = fine.face_moment[f];
        if (a > b) {
            std::swap(a, b);
            area = -area;
            moment = -moment;
        }
        const double weight = fine.face_area[f].norm();
        faces.push_back({pair_key(a, b), area, weight * fine.face_centroid[f], weight, moment});
    }
    for (const auto& g : gather(std::move(faces))) {
        level.face_cells.push_back({static_cast<std::int32_t>(g.key >> 32),
                                    static_cast<std::int32_t>(g.key & 0xffffffffu)});
        level.face_area.push_back(g.area);
        level.face_centroid.push_back(g.weighted_centroid / g.weight);
        level.face_moment.push_back(g.moment);
    }

    std::vector<Gathered<Dim>> boundary;
    for (std::size_t b = 0; b < fine.boundary_count(); ++b) {
        const auto p =
            static_cast<std::uint32_t>(parent[static_cast<std::size_t>(fine.boundary_cell[b])]);
        const double weight = fine.boundary_area[b].norm();
        boundary.push_back({pair_key(p, fine.boundary_side[b]), fine.boundary_area[b],
                            weight * fine.boundary_centroid[b], weight, fine.boundary_moment[b]});
    }
    for (const auto& g : gather(std::move(boundary))) {
        level.boundary_cell.push_back(static_cast<std::int32_t>(g.key >> 32));
        level.boundary_side.push_back(static_cast<std::uint8_t>(g.key & 0xffu));
        level.boundary_area.push_back(g.area);
        level.boundary_centroid.push_back(g.weighted_centroid / g.weight);
        level.boundary_moment.push_back(g.moment);
    }

    std::vector<Gathered<Dim>> walls;
    for (std::size_t w = 0; w < fine.wall_count(); ++w) {
        const auto p =
            static_cast<std::uint32_t>(parent[static_cast<std::size_t>(fine.wall_cell[w])]);
        const double weight = fine.wall_area[w].norm();
        walls.push_back({pair_key(p, static_cast<std::uint32_t>(fine.wall_component[w])),
                         fine.wall_area[w], weight * fine.wall_centroid[w], weight,
                         fine.wall_moment[w]});
    }
    for (const auto& g : gather(std::move(walls))) {
        level.wall_cell.push_back(static_cast<std::int32_t>(g.key >> 32));
        level.wall_component.push_back(static_cast<std::int32_t>(g.key & 0xffffffffu));
        level.wall_area.push_back(g.area);
        level.wall_centroid.push_back(g.weight > 0.0 ? Vec<Dim>(g.weighted_centroid / g.weight)
                                                     : level.centroid[g.key >> 32]);
        level.wall_moment.push_back(g.moment);
    }
    return level;
}

/// The signed dominant axis of an area vector, as a bit: 1 << (2 k) for +e_k, 1 << (2 k + 1)
/// for -e_k.
template <int Dim> unsigned facing_bit(const Vec<Dim>& area) {
    int axis = 0;
    for (int k = 1; k < Dim; ++k)
        if (std::abs(area[k]) > std::abs(area[axis])) axis = k;
    return 1u << (2 * axis + (area[axis] < 0.0 ? 1 : 0));
}

/// Per coarse cell of `parent` (`coarse_count` of them): whether it joins the flow on the two
/// sides of a thin wall, i.e. one of its cells has a wall piece facing +e_k and another cell
/// one facing -e_k. The mesher's agglomeration splits a group into its face-connected parts,
/// but the two sides of a thin wall that does not lie on a grid line (a pitched airfoil's
/// trailing edge, a canard's edges) stay connected around the wall's edge inside a coarse
/// box. Such a coarse cell averages the two sides into one state and its prolongation gives
/// both the same correction: AGARD CT5's pitched meshes stalled with 5 or more levels (0.4
/// orders in 150 W-cycles, thousands of positivity guards) and converge with them kept
/// apart. One cell with both facings (the trailing edge's tip) alone does not count.
template <int Dim> std::vector<bool> joins_two_sides(const FlowLevel<Dim>& below,
                                                     const std::vector<std::int32_t>& parent,
                                                     std::size_t coarse_count) {
    std::vector<unsigned> facings(below.cell_count(), 0u);
    for (std::size_t w = 0; w < below.wall_count(); ++w)
        facings[static_cast<std::size_t>(below.wall_cell[w])] |= facing_bit(below.wall_area[w]);
    // Per coarse cell and signed axis: how many of its cells face that way.
    std::vector<std::array<std::uint32_t, 2 * Dim>> count(coarse_count);
    for (auto& c : count) c.fill(0);
    for (std::size_t i = 0; i < facings.size(); ++i)
        for (int b = 0; b < 2 * Dim; ++b)
            count[static_cast<std::size_t>(parent[i])][static_cast<std::size_t>(b)] +=
                facings[i] >> b & 1u;
    // Per coarse cell and axis: how many of its cells face both ways themselves.
    std::vector<std::array<std::uint32_t, Dim>> both(coarse_count);
    for (auto& c : both) c.fill(0);
    for (std::size_t i = 0; i < facings.size(); ++i)
        for (int k = 0; k < Dim; ++k)
            both[static_cast<std::size_t>(parent[i])][static_cast<std::size_t>(k)] +=
                facings[i] >> (2 * k) & facings[i] >> (2 * k + 1) & 1u;
    std::vector<bool> joins(coarse_count, false);
    for (std::size_t p = 0; p < coarse_count; ++p)
        for (std::size_t k = 0; k < static_cast<std::size_t>(Dim); ++k) {
            const std::uint32_t plus = count[p][2 * k], minus = count[p][2 * k + 1];
            // Two different cells face the two ways, unless one cell alone faces both.
            if (plus > 0 && minus > 0 && !(plus == 1 && minus == 1 && both[p][k] == 1))
                joins[p] = true;
        }
    return joins;
}

/// The coarse levels: the mesher's parent maps, applied to each fine control volume's
/// representative (`stored_index`: its cell in the mesher's numbering; the identity without
/// merging), with the coarse cells that keep children renumbered in order and their volumes
/// summed from them. A coarse cell that joins the two sides of a thin wall (joins_two_sides)
/// is not formed: its cells stay apart, one coarse cell each, and are grouped again by their
/// parents at the next level. Without merging or such cells the maps and volumes are the
/// mesher's, bit for bit.
template <int Dim> void add_coarse_levels(const CartesianMesh<Dim>& mesh, int count,
                                          std::vector<std::int32_t> stored_index,
                                          std::vector<FlowLevel<Dim>>& levels) {
    std::size_t kept_apart = 0;
    for (int k = 1; k < count; ++k) {
        const auto& stored_parent = mesh.parent[static_cast<std::size_t>(k - 1)];
        const std::size_t stored_cells = mesh.coarse_volume[static_cast<std::size_t>(k - 1)].size();
        FlowLevel<Dim>& below = levels.back();
        const auto stored_parent_of = [&](std::size_t i) {
            return static_cast<std::size_t>(
                stored_parent[static_cast<std::size_t>(stored_index[i])]);
        };
        std::vector<std::int32_t> renumbered(stored_cells, -1), next_stored;
        for (std::size_t i = 0; i < below.cell_count(); ++i) renumbered[stored_parent_of(i)] = 0;
        for (std::size_t p = 0; p < stored_cells; ++p)
            if (renumbered[p] == 0) {
                renumbered[p] = static_cast<std::int32_t>(next_stored.size());
                next_stored.push_back(static_cast<std::int32_t>(p));
            }
        std::vector<std::int32_t> parent(below.cell_count());
        for (std::size_t i = 0; i < below.cell_count(); ++i)
            parent[i] = renumbered[stored_parent_of(i)];
        const std::vector<bool> joins = joins_two_sides(below, parent, next_stored.size());
        std::vector<bool> first_seen(next_stored.size(), false);
        for (std::size_t i = 0; i < below.cell_count(); ++i) {
            const auto p = static_cast<std::size_t>(parent[i]);
            if (!joins[p]) continue;
            if (!first_seen[p]) { // the first cell keeps the coarse cell, the others get their own
                first_seen[p] = true;
                continue;
            }
            parent[i] = static_cast<std::int32_t>(next_stored.size());
            next_stored.push_back(next_stored[p]);
            ++kept_apart;
        }
        std::vector<double> volume(next_stored.size(), 0.0);
        for (std::size_t i = 0; i < below.cell_count(); ++i)
            volume[static_cast<std::size_t>(parent[i])] += below.volume[i];
        // A level that barely coarsens (agglomeration stalls where siblings are already merged
        // or cut apart) costs a W-cycle more than it gives: stop there.
        if (static_cast<double>(volume.size()) > max_coarsening_ratio * below.cell_count()) break;
        below.parent = parent;
        levels.push_back(coarse_level(below, parent, volume));
        stored_index = std::move(next_stored);
    }
    if (kept_apart > 0)
        spdlog::debug("multigrid: {} cells kept apart from coarse cells that would join the two "
                      "sides of a thin wall",
                      kept_apart);
}

} // namespace

template <int Dim> std::vector<FlowLevel<Dim>>
make_flow_levels(const CartesianMesh<Dim>& mesh, int max_levels, double merge_fraction) {
    const int stored = 1 + static_cast<int>(mesh.parent.size());
    const int count = max_levels <= 0 ? stored : std::min(max_levels, stored);
    std::vector<FlowLevel<Dim>> levels;
    levels.reserve(static_cast<std::size_t>(count));
    levels.push_back(fine_level(mesh));
    if (merge_fraction > 0.0) {
        const CellMerging merging = small_cell_merging(mesh, levels.front(), merge_fraction);
        spdlog::info("small-cell merging: {} cut cells below {:g} of their leaf box ({} without "
                     "an interior face); {} cells merged into neighbours, {} control volumes, {} "
                     "still below the fraction",
                     merging.small_cells, merge_fraction, merging.isolated, merging.merged_cells,
                     mesh.cell_count() - merging.merged_cells, merging.small_volumes);
        if (merging.merged_cells > 0) {
            levels.front() = merge_cells(std::move(levels.front()), merging);
            add_coarse_levels(mesh, count, merging.representative, levels);
            return levels;
        }
    }
    std::vector<std::int32_t> identity(mesh.cell_count());
    std::iota(identity.begin(), identity.end(), 0);
    add_coarse_levels(mesh, count, std::move(identity), levels);
    return levels;
}

template <int Dim> double worst_closure(const FlowLevel<Dim>& level) {
    const std::size_t n = level.cell_count();
    std::vector<Vec<Dim>> sum(n, Vec<Dim>::Zero());
    std::vector<double> total(n, 0.0);
    auto add = [&](std::int32_t cell, const Vec<Dim>& area) {
        sum[static_cast<std::size_t>(cell)] += area;
        total[static_cast<std::size_t>(cell)] += area.norm();
    };
    for (std::size_t f = 0; f < level.face_count(); ++f) {
        add(level.face_cells[f][0], level.face_area[f]);
        add(level.face_cells[f][1], -level.face_area[f]);
    }
    for (std::size_t b = 0; b < level.boundary_count(); ++b)
        add(level.boundary_cell[b], level.boundary_area[b]);
    for (std::size_t w = 0; w < level.wall_count(); ++w)
        add(level.wall_cell[w], level.wall_area[w]);
    double worst = 0.0;
    for (std::size_t i = 0; i < n; ++i)
        if (total[i] > 0.0) worst = std::max(worst, sum[i].norm() / total[i]);
    return worst;
}

template <int Dim> void release_reconstruction_points(FlowLevel<Dim>& level) {
    auto drop = [](auto& v) { std::remove_reference_t<decltype(v)>().swap(v); };
    drop(level.face_centroid);
    drop(level.boundary_centroid);
    drop(level.wall_centroid);
}

template void release_reconstruction_points(FlowLevel<2>&);
template void release_reconstruction_points(FlowLevel<3>&);
template std::vector<FlowLevel<2>> make_flow_levels(const CartesianMesh<2>&, int, double);
template std::vector<FlowLevel<3>> make_flow_levels(const CartesianMesh<3>&, int, double);
template double worst_closure(const FlowLevel<2>&);
template double worst_closure(const FlowLevel<3>&);

} // namespace cartwheel
