#include "solver/output/vtk_solution.hpp"

#include "common/io/vtk_output.hpp"
#include "common/mesh/grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cartwheel {

namespace {

/// Centroid and unit normal (into the fluid, common/geometry/surface.hpp) of facet `f`; the
/// normal is zero for a degenerate facet.
template <int Dim> std::pair<Vec<Dim>, Vec<Dim>> facet_frame(const Surface<Dim>& s, std::size_t f) {
    const auto& ids = s.facets[f];
    Vec<Dim> centre = Vec<Dim>::Zero();
    for (std::int32_t v : ids) centre += s.vertices[static_cast<std::size_t>(v)];
    centre /= Dim;
    const Vec<Dim> e =
        s.vertices[static_cast<std::size_t>(ids[1])] - s.vertices[static_cast<std::size_t>(ids[0])];
    Vec<Dim> n;
    if constexpr (Dim == 3)
        n = e.cross(Vec3(s.vertices[static_cast<std::size_t>(ids[2])] -
                         s.vertices[static_cast<std::size_t>(ids[0])]));
    else
        n = Vec2(e.y(), -e.x());
    const double length = n.norm();
    return {centre, length > 0.0 ? Vec<Dim>(n / length) : Vec<Dim>::Zero()};
}

/// Wall pieces of every cell (CSR over the fine level's wall list).
struct CellWalls {
    std::vector<std::size_t> offset;
    std::vector<std::size_t> wall;
};

template <int Dim> CellWalls cell_walls(const FlowLevel<Dim>& fine) {
    CellWalls cw;
    cw.offset.assign(fine.cell_count() + 1, 0);
    for (std::int32_t c : fine.wall_cell) ++cw.offset[static_cast<std::size_t>(c) + 1];
    for (std::size_t i = 0; i < fine.cell_count(); ++i) cw.offset[i + 1] += cw.offset[i];
    cw.wall.resize(fine.wall_count());
    std::vector<std::size_t> next(cw.offset.begin(), cw.offset.end() - 1);
    for (std::size_t w = 0; w < fine.wall_count(); ++w)
        cw.wall[next[static_cast<std::size_t>(fine.wall_cell[w])]++] = w;
    return cw;
}

} // namespace

template <int Dim> std::vector<double> wall_pressures(const LevelResidual<Dim>& fine,
                                                      const std::vector<Conserved<Dim>>& q) {
    const FlowLevel<Dim>& level = fine.level();
    std::vector<double> p(level.cell_count());
    for (std::size_t i = 0; i < p.size(); ++i) p[i] = fine.gas().template primitive<Dim>(q[i]).p;
    std::vector<double> force(p.size(), 0.0), area(p.size(), 0.0);
    const auto& flux = fine.wall_fluxes();
    for (std::size_t w = 0; w < level.wall_count(); ++w) {
        const double a = level.wall_area[w].norm();
        if (!(a > 0.0)) continue;
        const auto cell = static_cast<std::size_t>(level.wall_cell[w]);
        // The momentum flux through the area vector A is p_wall A: its normal part over |A|.
        force[cell] += flux[w].template segment<Dim>(1).dot(level.wall_area[w]) / a;
        area[cell] += a;
    }
    for (std::size_t i = 0; i < p.size(); ++i)
        if (area[i] > 0.0) p[i] = force[i] / area[i];
    return p;
}

template <int Dim>
std::vector<std::int64_t> facet_cells(const CartesianMesh<Dim>& mesh, const FlowLevel<Dim>& fine) {
    const Surface<Dim>& surface = mesh.wetted_surface;
    const Grid<Dim> grid = grid_of(mesh);
    const CellWalls walls = cell_walls(fine);
    // The nudge into the fluid: far below the finest cell of the mesh, far above round-off.
    int finest = 0;
    for (std::uint8_t l : mesh.level) finest = std::max(finest, int{l});
    const double nudge = 1e-3 * grid.cell_size(finest).minCoeff();

    // How near `x`, the centre of a facet of unit normal `normal` (out of the body), lies to
    // the wall pieces of the control volume of mesh cell `i` (max if none): the distance to the
    // plane of a piece that faces the facet's way (area vector into the body), its centroid's
    // distance breaking ties; a piece facing the other way (the far face of a thin plate in a
    // split leaf) counts only after every piece that faces the right way. The mesher merges the
    // coplanar pieces of a control volume, so a facet's own piece can have its centroid far
    // from the facet's while its plane passes through it.
    auto wall_distance = [&](std::size_t i, const Vec<Dim>& x, const Vec<Dim>& normal) {
        const std::size_t c = fine.control_volume_of(i);
        double best = std::numeric_limits<double>::max();
        for (std::size_t k = walls.offset[c]; k < walls.offset[c + 1]; ++k) {
            const std::size_t w = walls.wall[k];
            const double a = fine.wall_area[w].norm();
            if (!(a > 0.0)) continue;
            const Vec<Dim> to_x = x - fine.wall_centroid[w];
            const bool facing = fine.wall_area[w].dot(normal) < 0.0;
            const double plane = std::abs(fine.wall_area[w].dot(to_x)) / a;
            const double score = facing ? plane + 1e-3 * to_x.norm() : 1e30 * (1.0 + to_x.norm());
            best = std::min(best, score);
        }
        return best;
    };
    // The region of leaf cells [first, last) with a wall piece nearest `x`, or -1.
    auto nearest_wall_cell = [&](std::pair<std::size_t, std::size_t> range, const Vec<Dim>& x,
                                 const Vec<Dim>& normal) {
        std::int64_t best = -1;
        double best_distance = std::numeric_limits<double>::max();
        for (std::size_t c = range.first; c < range.second; ++c)
            if (const double d = wall_distance(c, x, normal); d < best_distance) {
                best_distance = d;
                best = static_cast<std::int64_t>(c);
            }
        return best;
    };
    std::vector<std::int64_t> cell(surface.facet_count(), -1);
    for (std::size_t f = 0; f < surface.facet_count(); ++f) {
        const auto [centre, normal] = facet_frame(surface, f);
        // The leaf holding the centroid, if it has a wall piece.
        const auto on_facet = cells_at(grid, mesh, centre);
        std::int64_t c = nearest_wall_cell(on_facet, centre, normal);
        if (c >= 0) {
            cell[f] = c;
            continue;
        }
        // A facet lying in a face of its leaf: its wall piece is in a leaf beside it (the
        // fluid side, or the neighbour a zero-volume sliver gave its wall to). The nearest
        // wall piece of the leaves a nudge away, along the normal and the axes.
        std::vector<Vec<Dim>> probes{centre + nudge * normal, centre - nudge * normal};
        for (int a = 0; a < Dim; ++a)
            for (double side : {-1.0, 1.0}) {
                probes.push_back(centre);
                probes.back()[a] += side * nudge;
            }
        double best = std::numeric_limits<double>::max();
        for (const Vec<Dim>& x : probes) {
            const auto range = cells_at(grid, mesh, x);
            const std::int64_t k = nearest_wall_cell(range, centre, normal);
            if (k < 0) continue;
            const double d = wall_distance(static_cast<std::size_t>(k), centre, normal);
            if (d < best) {
                best = d;
                c = k;
            }
        }
        // No wall piece near (the facet only touches fluid leaves): a cell's own pressure.
        if (c < 0 && on_facet.first < on_facet.second)
            c = static_cast<std::int64_t>(on_facet.first);
        for (std::size_t k = 0; c < 0 && k < probes.size(); ++k)
            if (const auto range = cells_at(grid, mesh, probes[k]); range.first < range.second)
                c = static_cast<std::int64_t>(range.first);
        cell[f] = c;
    }
    for (std::int64_t& c : cell) // mesh cells to their control volumes
        if (c >= 0)
            c = static_cast<std::int64_t>(fine.control_volume_of(static_cast<std::size_t>(c)));
    return cell;
}

template <int Dim>
void write_solution_vtu(const std::filesystem::path& path, const CartesianMesh<Dim>& mesh,
                        const FlowLevel<Dim>& fine, const Gas& gas,
                        const Primitive<Dim>& freestream, const std::vector<Conserved<Dim>>& q,
                        const std::vector<Conserved<Dim>>& r, const PointPlacement* placement) {
    const std::size_t n = mesh.cell_count();
    if (q.size() != fine.cell_count() || r.size() != fine.cell_count() ||
        (fine.control_volume.empty() ? fine.cell_count() != n : fine.control_volume.size() != n))
        throw std::invalid_argument("write_solution_vtu: mesh, level and state sizes differ");
    std::vector<Coords<Dim>> lo, hi;
    cell_boxes<Dim>(mesh, lo, hi);
    enum : std::size_t {
        density,
        velocity,
        pressure,
        mach,
        cp,
        entropy,
        level,
        region,
        cut,
        residual
    };
    std::vector<CellField> fields = {{"density", {}}, {"velocity", {}, 3}, {"pressure", {}},
                                     {"mach", {}},    {"cp", {}},          {"entropy_error", {}},
                                     {"level", {}},   {"region", {}},      {"cut", {}},
                                     {"residual", {}}};
    for (CellField& field : fields)
        field.values.resize(n * static_cast<std::size_t>(field.components));
    const double q_inf = 0.5 * freestream.rho * freestream.u.squaredNorm();
    const double s_inf = gas.entropy(freestream);
    constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t c = fine.control_volume_of(i); // a merged cell shows its volume's values
        const Primitive<Dim> w = gas.primitive<Dim>(q[c]);
        const bool physical = w.rho > 0.0 && w.p > 0.0;
        fields[density].values[i] = w.rho;
        std::array<double, 3> u{0.0, 0.0, 0.0};
        for (int d = 0; d < Dim; ++d) u[static_cast<std::size_t>(d)] = w.u[d];
        if (placement) { // turned only: the velocity of the fluid, not of the frame
            PointPlacement turn = *placement;
            turn.pivot = {0.0, 0.0, 0.0};
            u = turn.apply(u);
        }
        for (std::size_t d = 0; d < 3; ++d) fields[velocity].values[3 * i + d] = u[d];
        fields[pressure].values[i] = w.p;
        fields[mach].values[i] = physical ? w.u.norm() / gas.sound_speed(w) : nan;
        fields[cp].values[i] = q_inf > 0.0 ? (w.p - freestream.p) / q_inf : 0.0;
        fields[entropy].values[i] = physical ? gas.entropy(w) / s_inf - 1.0 : nan;
        fields[level].values[i] = mesh.level[i];
        fields[region].values[i] = mesh.region[i];
        fields[cut].values[i] = (mesh.flags[i] & cell_cut) ? 1.0 : 0.0;
        fields[residual].values[i] = r[c][0] / fine.volume[c];
    }
    write_box_cells_vtu<Dim>(path, lo, hi, fields, placement);
}

template <int Dim> void
write_surface_cp_vtp(const std::filesystem::path& path, const CartesianMesh<Dim>& mesh,
                     const Primitive<Dim>& freestream, const std::vector<std::int64_t>& facet_cell,
                     const std::vector<double>& wall_pressure, const PointPlacement* placement) {
    if (facet_cell.size() != mesh.wetted_surface.facet_count() ||
        std::any_of(facet_cell.begin(), facet_cell.end(), [&](std::int64_t c) {
            return c >= static_cast<std::int64_t>(wall_pressure.size());
        }))
        throw std::invalid_argument("write_surface_cp_vtp: one control volume (with a wall "
                                    "pressure) per facet expected");
    const double q_inf = 0.5 * freestream.rho * freestream.u.squaredNorm();
    FacetField cp{"cp", 1, {}}, pressure{"pressure", 1, {}}, source{"cell", 1, {}};
    for (std::int64_t c : facet_cell) {
        const double p = c >= 0 ? wall_pressure[static_cast<std::size_t>(c)] : freestream.p;
        pressure.values.push_back(p);
        cp.values.push_back(q_inf > 0.0 ? (p - freestream.p) / q_inf : 0.0);
        source.values.push_back(static_cast<double>(c));
    }
    write_surface_vtp(path, mesh.wetted_surface, {cp, pressure, source}, placement);
}

template std::vector<double> wall_pressures(const LevelResidual<2>&,
                                            const std::vector<Conserved<2>>&);
template std::vector<double> wall_pressures(const LevelResidual<3>&,
                                            const std::vector<Conserved<3>>&);
template std::vector<std::int64_t> facet_cells(const CartesianMesh<2>&, const FlowLevel<2>&);
template std::vector<std::int64_t> facet_cells(const CartesianMesh<3>&, const FlowLevel<3>&);
template void write_solution_vtu(const std::filesystem::path&, const CartesianMesh<2>&,
                                 const FlowLevel<2>&, const Gas&, const Primitive<2>&,
                                 const std::vector<Conserved<2>>&, const std::vector<Conserved<2>>&,
                                 const PointPlacement*);
template void write_solution_vtu(const std::filesystem::path&, const CartesianMesh<3>&,
                                 const FlowLevel<3>&, const Gas&, const Primitive<3>&,
                                 const std::vector<Conserved<3>>&, const std::vector<Conserved<3>>&,
                                 const PointPlacement*);
template void write_surface_cp_vtp(const std::filesystem::path&, const CartesianMesh<2>&,
                                   const Primitive<2>&, const std::vector<std::int64_t>&,
                                   const std::vector<double>&, const PointPlacement*);
template void write_surface_cp_vtp(const std::filesystem::path&, const CartesianMesh<3>&,
                                   const Primitive<3>&, const std::vector<std::int64_t>&,
                                   const std::vector<double>&, const PointPlacement*);

} // namespace cartwheel
