#include "mesher/build_mesh.hpp"

#include "common/core/disjoint_sets.hpp"
#include "common/core/error.hpp"
#include "common/log/log.hpp"
#include "common/log/progress.hpp"
#include "mesher/agglomerate.hpp"
#include "mesher/cutcell/cut_cell.hpp"
#include "mesher/octree/grid.hpp"
#include "mesher/octree/refine.hpp"
#include "mesher/surface/inside.hpp"
#include "mesher/surface/union.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <limits>
#include <memory>
#include <numeric>
#include <span>
#include <type_traits>

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <tbb/parallel_for.h>

namespace cartwheel {

namespace {

template <int Dim> using InsideTest = std::conditional_t<Dim == 3, InsideTest3, InsideTest2>;

template <int Dim> Coords<Dim> coords(const Vec<Dim>& v) {
    Coords<Dim> c;
    for (int a = 0; a < Dim; ++a) c[static_cast<std::size_t>(a)] = v[a];
    return c;
}

template <int Dim> Bounds<Dim> bounds_of(const Box<Dim>& box) { return {box.lo, box.hi}; }

template <int Dim> double box_measure(const Box<Dim>& box) { return (box.hi - box.lo).prod(); }

/// The Cartesian face `face` of `box` as a degenerate box.
template <int Dim> Bounds<Dim> face_box(const Box<Dim>& box, int face) {
    Bounds<Dim> f{box.lo, box.hi};
    const int axis = face / 2;
    if (face % 2 == 0)
        f.hi[axis] = box.lo[axis];
    else
        f.lo[axis] = box.hi[axis];
    return f;
}

template <int Dim> double face_measure(const Box<Dim>& box, int axis) {
    double a = 1.0;
    for (int k = 0; k < Dim; ++k)
        if (k != axis) a *= box.hi[k] - box.lo[k];
    return a;
}

template <int Dim> Vec<Dim> face_centre(const Box<Dim>& box, int face) {
    Vec<Dim> c = 0.5 * (box.lo + box.hi);
    c[face / 2] = face % 2 == 0 ? box.lo[face / 2] : box.hi[face / 2];
    return c;
}

/// The geometry must sit strictly inside the root box: uncut leaves touching the domain
/// boundary are taken as fluid, and far-field faces must not cut the body.
template <int Dim>
void require_inside_domain(const Surface<Dim>& surface, const Grid<Dim>& grid, const Case& c) {
    const Bounds<Dim> b = bounds(surface);
    for (int a = 0; a < Dim; ++a)
        if (!(b.lo[a] > grid.lo()[a] && b.hi[a] < grid.hi()[a]))
            throw InputError(fmt::format(
                "{}: the geometry spans [{:.6g}, {:.6g}] along {} but the domain box is "
                "[{:.6g}, {:.6g}]: the geometry must lie strictly inside the domain",
                c.info.file.string(), b.lo[a], b.hi[a], "xyz"[a], grid.lo()[a], grid.hi()[a]));
}

/// Per leaf: what it is, and where its control volumes start.
struct LeafInfo {
    static constexpr std::int32_t none = -1;
    std::vector<std::int32_t> cut;      ///< index into the cut cells, or none
    std::vector<std::int8_t> solid;     ///< uncut leaves: 1 solid, 0 fluid, -1 undecided
    std::vector<std::int32_t> first_cv; ///< first control volume, or none (solid)
};

/// A fluid piece of one side of a face: the control volume it belongs to and its geometry.
template <int Dim> struct SidePiece {
    std::int32_t cv = -1;  ///< control volume, or -1 - sliver index
    std::int32_t key = -1; ///< FacePiece::key (-1: the whole face, or bounded by edges only)
    double area = 0.0;
    Vec<Dim> centroid;
};

/// Debug line (mesher -v): time and peak memory after a stage.
void log_stage(const char* stage, std::chrono::steady_clock::time_point start) {
    spdlog::debug("{:<22} {:7.2f} s, peak memory {:6.0f} MB", stage,
                  std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(),
                  static_cast<double>(peak_memory_bytes()) / 1e6);
}

} // namespace

template <int Dim>
CartesianMesh<Dim> build_cut_cell_mesh(const Case& c, const Surface<Dim>& surface,
                                       const MeshOptions& options, MeshSummary& summary,
                                       Surface<Dim>* united_out) {
    const auto start = std::chrono::steady_clock::now();
    if (options.multigrid_levels < 1) throw InputError("multigrid levels must be >= 1");
    const Grid<Dim> grid(c.domain);
    require_inside_domain(surface, grid, c);

    // Step 2: the wetted surface.
    Surface<Dim> wet = surface_union(surface);
    log_stage("union", start);
    const RefinedOctree<Dim> octree = build_octree(grid, wet, make_refine_request(c, wet));
    log_stage("octree", start);
    const LinearOctree<Dim>& tree = octree.tree;
    const std::size_t n = tree.size();

    summary = MeshSummary{};
    summary.leaves = n;
    summary.leaves_per_level = tree.level_counts();
    summary.body_volume = enclosed_volume(wet);
    summary.box_volume = (grid.hi() - grid.lo()).prod();

    // Step 4: exact cut cells, in parallel.
    LeafInfo info;
    info.cut.assign(n, LeafInfo::none);
    info.solid.assign(n, -1);
    std::vector<std::size_t> cut_leaves;
    for (std::size_t i = 0; i < n; ++i)
        if (!octree.facets_of(i).empty()) {
            info.cut[i] = static_cast<std::int32_t>(cut_leaves.size());
            cut_leaves.push_back(i);
        }
    summary.cut_leaves = cut_leaves.size();
    // The ray classifier is only needed until the uncut leaves are decided.
    auto inside = std::make_unique<InsideTest<Dim>>(wet);
    // Exact status of the (perturbed) grid point `point` on the closed box of `leaf`: parity
    // along +x against the facets of the leaves the ray passes through, found by walking
    // face neighbours in +x to the domain boundary.
    auto exact_inside = [&](std::size_t leaf, const Vec<Dim>& point) {
        std::vector<std::int32_t> facets;
        std::vector<std::size_t> next;
        for (std::size_t at = leaf;;) {
            const auto own = octree.facets_of(at);
            facets.insert(facets.end(), own.begin(), own.end());
            tree.face_neighbours(at, 1, next);
            std::size_t found = LinearOctree<Dim>::npos;
            for (std::size_t k : next) {
                const Box<Dim> b = grid.cell_box(tree.key(k));
                bool on = true;
                for (int a = 1; a < Dim; ++a) on = on && b.lo[a] <= point[a] && point[a] <= b.hi[a];
                if (on) {
                    found = k;
                    break;
                }
            }
            if (found == LinearOctree<Dim>::npos) break;
            at = found;
        }
        std::sort(facets.begin(), facets.end());
        facets.erase(std::unique(facets.begin(), facets.end()), facets.end());
        return is_inside_perturbed<Dim>(point, wet, facets);
    };
    std::vector<CutCell<Dim>> cuts(cut_leaves.size());
    std::atomic<std::size_t> seeded{0};
    {
        Progress progress("cut cells", cut_leaves.size());
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, cut_leaves.size(), 256),
                          [&](const tbb::blocked_range<std::size_t>& range) {
                              for (std::size_t k = range.begin(); k != range.end(); ++k) {
                                  const std::size_t leaf = cut_leaves[k];
                                  const Box<Dim> box = grid.cell_box(tree.key(leaf));
                                  const auto facets = octree.facets_of(leaf);
                                  compute_cut_cell(bounds_of(box), wet, facets, false, cuts[k]);
                                  // No cell edge crossed: the corners take the lo corner's
                                  // exact status (a ray vote is unreliable there: the lo
                                  // corner may lie on the surface).
                                  if (cuts[k].used_seed) {
                                      ++seeded;
                                      if (exact_inside(leaf, box.lo))
                                          compute_cut_cell(bounds_of(box), wet, facets, true,
                                                           cuts[k]);
                                  }
                              }
                              progress.advance(range.size());
                          });
    }
    summary.seeded_cut_cells = seeded;
    log_stage("cut cells", start);

    // Step 5: uncut leaves, by connected sets of face neighbours. A set next to a cut leaf
    // takes the exact status of a shared corner; any other set touches the domain boundary
    // (fluid) or is decided by a ray vote at its first leaf's centre.
    {
        DisjointSets sets(n);
        auto find = [&](std::size_t x) { return sets.find(static_cast<std::int32_t>(x)); };
        std::vector<std::size_t> nb;
        std::vector<std::int8_t> set_status(n, -1); // by root
        std::vector<std::size_t> pending_roots;
        for (std::size_t i = 0; i < n; ++i) {
            if (info.cut[i] != LeafInfo::none) continue;
            for (int f = 0; f < 2 * Dim; ++f) {
                tree.face_neighbours(i, f, nb);
                for (std::size_t j : nb)
                    if (info.cut[j] == LeafInfo::none)
                        sets.unite(static_cast<std::int32_t>(i), static_cast<std::int32_t>(j));
            }
        }
        // Seeds: corners shared with cut leaves; domain boundary; then ray votes.
        for (std::size_t i = 0; i < n; ++i) {
            if (info.cut[i] != LeafInfo::none) continue;
            const auto root = static_cast<std::size_t>(find(i));
            if (set_status[root] >= 0) continue;
            const Box<Dim> box = grid.cell_box(tree.key(i));
            for (int f = 0; f < 2 * Dim && set_status[root] < 0; ++f) {
                tree.face_neighbours(i, f, nb);
                if (nb.empty()) {
                    set_status[root] = 0; // the domain boundary is fluid
                    break;
                }
                for (std::size_t j : nb) {
                    if (info.cut[j] == LeafInfo::none) continue;
                    // A corner of the cut leaf j that lies on the closed box of i.
                    const Box<Dim> other = grid.cell_box(tree.key(j));
                    const CutCell<Dim>& cell = cuts[static_cast<std::size_t>(info.cut[j])];
                    for (std::uint32_t corner = 0; corner < (1u << Dim); ++corner) {
                        Vec<Dim> p;
                        bool on_box = true;
                        for (int a = 0; a < Dim; ++a) {
                            p[a] = (corner >> a) & 1u ? other.hi[a] : other.lo[a];
                            on_box = on_box && p[a] >= box.lo[a] && p[a] <= box.hi[a];
                        }
                        if (on_box) {
                            set_status[root] = (cell.corner_inside >> corner) & 1u ? 1 : 0;
                            break;
                        }
                    }
                    if (set_status[root] >= 0) break;
                }
            }
            if (set_status[root] < 0) pending_roots.push_back(i);
        }
        for (std::size_t i : pending_roots) {
            const auto root = static_cast<std::size_t>(find(i));
            if (set_status[root] >= 0) continue;
            const Box<Dim> box = grid.cell_box(tree.key(i));
            const Vec<Dim> centre = 0.5 * (box.lo + box.hi);
            const InsideVote vote = inside->classify(centre);
            const bool solid = vote.certain ? vote.inside : exact_inside(i, box.lo);
            set_status[root] = solid ? 1 : 0;
        }
        for (std::size_t i = 0; i < n; ++i)
            if (info.cut[i] == LeafInfo::none)
                info.solid[i] = set_status[static_cast<std::size_t>(find(i))];
    }

    inside.reset();
    log_stage("classification", start);

    // Control volumes, in leaf (curve) order.
    CartesianMesh<Dim> mesh;
    for (int a = 0; a < Dim; ++a) {
        mesh.lo[static_cast<std::size_t>(a)] = grid.lo()[a];
        mesh.hi[static_cast<std::size_t>(a)] = grid.hi()[a];
        mesh.root_cells[static_cast<std::size_t>(a)] =
            grid.root_cells()[static_cast<std::size_t>(a)];
    }
    mesh.components = wet.components;
    mesh.case_name = c.info.name;
    info.first_cv.assign(n, LeafInfo::none);
    for (std::size_t i = 0; i < n; ++i) {
        const Box<Dim> box = grid.cell_box(tree.key(i));
        auto add = [&](double volume, const Vec<Dim>& centroid, std::uint8_t region,
                       std::uint8_t flags) {
            mesh.morton.push_back(tree.code(i));
            mesh.level.push_back(static_cast<std::uint8_t>(tree.level(i)));
            mesh.region.push_back(region);
            mesh.flags.push_back(flags);
            mesh.volume.push_back(volume);
            mesh.centroid.push_back(coords<Dim>(centroid));
        };
        if (info.cut[i] == LeafInfo::none) {
            if (info.solid[i] == 1) {
                ++summary.solid_leaves;
                continue;
            }
            info.first_cv[i] = static_cast<std::int32_t>(mesh.volume.size());
            add(box_measure(box), 0.5 * (box.lo + box.hi), 0, 0);
            continue;
        }
        const CutCell<Dim>& cell = cuts[static_cast<std::size_t>(info.cut[i])];
        summary.slivers += cell.slivers.size();
        if (cell.regions.empty()) {
            ++summary.solid_leaves;
            continue;
        }
        if (cell.regions.size() > 1) ++summary.split_leaves;
        info.first_cv[i] = static_cast<std::int32_t>(mesh.volume.size());
        const std::uint8_t flags =
            static_cast<std::uint8_t>(cell_cut | (cell.regions.size() > 1 ? cell_split : 0));
        for (std::size_t r = 0; r < cell.regions.size(); ++r)
            add(cell.regions[r].volume, cell.regions[r].centroid, static_cast<std::uint8_t>(r),
                flags);
    }

    // Fluid pieces of one side of a face. `sub_face` is the shared face (the finer side's).
    auto side_pieces = [&](std::size_t leaf, int face, const Bounds<Dim>& sub_face,
                           bool whole_face_is_sub, std::vector<SidePiece<Dim>>& out) {
        out.clear();
        if (info.first_cv[leaf] == LeafInfo::none && info.cut[leaf] == LeafInfo::none) return;
        const Box<Dim> box = grid.cell_box(tree.key(leaf));
        if (info.cut[leaf] == LeafInfo::none) {
            Vec<Dim> centre = 0.5 * (sub_face.lo + sub_face.hi);
            double area = 1.0;
            for (int a = 0; a < Dim; ++a)
                if (a != face / 2) area *= sub_face.hi[a] - sub_face.lo[a];
            out.push_back({info.first_cv[leaf], -1, area, centre});
            return;
        }
        const CutCell<Dim>& cell = cuts[static_cast<std::size_t>(info.cut[leaf])];
        auto owner = [&](std::int32_t region) {
            return region >= 0 ? info.first_cv[leaf] + region : region;
        };
        if (whole_face_is_sub) {
            for (const FacePiece<Dim>& p : cell.face_pieces)
                if (p.face == face) out.push_back({owner(p.region), p.key, p.area, p.centroid});
        } else {
            std::vector<FacePiece<Dim>> pieces;
            face_fluid_pieces(bounds_of(box), face, sub_face, wet, octree.facets_of(leaf), cell,
                              pieces);
            for (const FacePiece<Dim>& p : pieces)
                out.push_back({owner(p.region), p.key, p.area, p.centroid});
        }
    };

    // Step 6: faces, each enumerated once by its finer side (the lower one at equal levels).
    // About Dim faces per control volume: reserve rather than let the arrays double.
    {
        const auto estimate = static_cast<std::size_t>((Dim + 0.15) * mesh.volume.size());
        mesh.face_cells.reserve(estimate);
        mesh.face_axis.reserve(estimate);
        mesh.face_area.reserve(estimate);
        mesh.face_centroid.reserve(estimate);
        std::size_t walls = 0;
        for (const CutCell<Dim>& cell : cuts) walls += cell.walls.size();
        mesh.wall_cell.reserve(walls);
        mesh.wall_component.reserve(walls);
        mesh.wall_area.reserve(walls);
        mesh.wall_centroid.reserve(walls);
    }
    std::vector<std::size_t> nb;
    std::vector<SidePiece<Dim>> mine, theirs;
    std::size_t unmatched = 0;
    std::string first_unmatched;
    auto add_face = [&](std::int32_t owner, std::int32_t neighbour, int axis, double area,
                        const Vec<Dim>& centroid) {
        if (!(area > 0.0)) return;
        mesh.face_cells.push_back({owner, neighbour});
        mesh.face_axis.push_back(static_cast<std::uint8_t>(axis));
        mesh.face_area.push_back(area);
        mesh.face_centroid.push_back(coords<Dim>(centroid));
    };
    // A sliver (a fluid film of zero volume on a body face lying in a cell face) is the body
    // surface itself in the perturbation limit: the face a control volume shares with it is
    // a wall of that control volume, with the face's outward area vector. Closure is kept
    // exactly; the component is that of the sliver's wall piece facing the same way.
    auto sliver_wall = [&](std::size_t sliver_leaf, std::int32_t sliver, std::int32_t into,
                           const Vec<Dim>& area_vector, const Vec<Dim>& centroid) {
        const CutCell<Dim>& cell = cuts[static_cast<std::size_t>(info.cut[sliver_leaf])];
        std::int32_t component = -1;
        double best = -std::numeric_limits<double>::infinity();
        for (const WallPiece<Dim>& w : cell.walls)
            if (w.region == sliver && w.area_vector.dot(area_vector) > best) {
                best = w.area_vector.dot(area_vector);
                component = w.component;
            }
        if (component < 0) throw std::logic_error("mesh assembly: a sliver without walls");
        mesh.wall_cell.push_back(into);
        mesh.wall_component.push_back(component);
        mesh.wall_area.push_back(coords<Dim>(area_vector));
        mesh.wall_centroid.push_back(coords<Dim>(centroid));
        ++summary.sliver_walls;
    };
    for (std::size_t i = 0; i < n; ++i) {
        if (info.first_cv[i] == LeafInfo::none && info.cut[i] == LeafInfo::none) continue;
        const Box<Dim> box = grid.cell_box(tree.key(i));
        for (int f = 0; f < 2 * Dim; ++f) {
            const int axis = f / 2;
            const bool upper = f % 2 == 1;
            tree.face_neighbours(i, f, nb);
            const Bounds<Dim> shared = face_box(box, f);
            if (nb.empty()) { // the domain boundary
                side_pieces(i, f, shared, true, mine);
                for (const SidePiece<Dim>& p : mine)
                    if (p.cv >= 0) add_face(p.cv, -1 - f, axis, p.area, p.centroid);
                continue;
            }
            if (nb.size() != 1) continue; // finer neighbours enumerate these faces
            const std::size_t j = nb[0];
            if (tree.level(j) == tree.level(i) && !upper) continue;
            const bool j_coarser = tree.level(j) < tree.level(i);
            side_pieces(i, f, shared, true, mine);
            side_pieces(j, f ^ 1, shared, !j_coarser, theirs);
            // Pair the pieces. An uncut fluid side is one whole piece that pairs with each
            // piece of the other side; two cut sides pair their pieces by key.
            const bool i_cut = info.cut[i] != LeafInfo::none;
            const bool j_cut = info.cut[j] != LeafInfo::none;
            auto pair_up = [&](const SidePiece<Dim>& p, const SidePiece<Dim>& q,
                               const SidePiece<Dim>& geometry) {
                Vec<Dim> e = Vec<Dim>::Zero();
                e[axis] = geometry.area; // from the lower side to the upper side
                const Vec<Dim> out_of_i = upper ? e : Vec<Dim>(-e);
                if (p.cv < 0 && q.cv >= 0)
                    sliver_wall(i, p.cv, q.cv, -out_of_i, geometry.centroid);
                else if (q.cv < 0 && p.cv >= 0)
                    sliver_wall(j, q.cv, p.cv, out_of_i, geometry.centroid);
                else if (p.cv >= 0 && q.cv >= 0)
                    add_face(upper ? p.cv : q.cv, upper ? q.cv : p.cv, axis, geometry.area,
                             geometry.centroid);
            };
            if (!i_cut && !j_cut) {
                if (!mine.empty() && !theirs.empty()) pair_up(mine[0], theirs[0], mine[0]);
            } else if (!i_cut) {
                if (!mine.empty())
                    for (const SidePiece<Dim>& q : theirs) pair_up(mine[0], q, q);
                else if (!theirs.empty() && unmatched++ == 0) // fluid facing a solid leaf
                    first_unmatched = fmt::format("leaf {} (solid) face {}", i, f);
            } else if (!j_cut) {
                if (!theirs.empty())
                    for (const SidePiece<Dim>& p : mine) pair_up(p, theirs[0], p);
                else if (!mine.empty() && unmatched++ == 0)
                    first_unmatched = fmt::format("leaf {} face {} (solid)", j, f ^ 1);
            } else {
                for (const SidePiece<Dim>& p : mine) {
                    const auto q =
                        std::find_if(theirs.begin(), theirs.end(),
                                     [&](const SidePiece<Dim>& x) { return x.key == p.key; });
                    if (q == theirs.end()) {
                        if (unmatched++ == 0)
                            first_unmatched = fmt::format("leaf {} (level {}) face {}, key {}", i,
                                                          tree.level(i), f, p.key);
                        continue;
                    }
                    pair_up(p, *q, p);
                }
            }
        }
    }
    if (unmatched > 0)
        throw std::logic_error(fmt::format("mesh assembly: {} face pieces found no partner "
                                           "across their face (first: {})",
                                           unmatched, first_unmatched));

    log_stage("faces", start);

    // Wall pieces of the regions.
    for (std::size_t k = 0; k < cut_leaves.size(); ++k) {
        const std::size_t leaf = cut_leaves[k];
        for (const WallPiece<Dim>& w : cuts[k].walls) {
            if (w.region < 0) continue; // slivers: their neighbours' walls, above
            mesh.wall_cell.push_back(info.first_cv[leaf] + w.region);
            mesh.wall_component.push_back(w.component);
            mesh.wall_area.push_back(coords<Dim>(w.area_vector));
            mesh.wall_centroid.push_back(coords<Dim>(w.centroid));
        }
    }

    log_stage("walls", start);

    // Step 7: coarse levels. Each pass groups every control volume with the others of its
    // parent octree cell (a level-0 cell is its own parent), split by connectivity.
    std::vector<CutCell<Dim>>().swap(cuts); // the cut-cell results are in the mesh now
    std::vector<std::int32_t>().swap(info.cut);
    {
        std::vector<std::uint64_t> code(mesh.morton.begin(), mesh.morton.end());
        std::vector<int> level(mesh.level.begin(), mesh.level.end());
        std::vector<std::array<std::int32_t, 2>> coarse_faces;
        std::span<const std::array<std::int32_t, 2>> faces = mesh.face_cells;
        std::span<const double> volume = mesh.volume;
        summary.multigrid_cells.push_back(volume.size());
        for (int pass = 1; pass < options.multigrid_levels; ++pass) {
            // Group ids: control volumes of the same parent cell (code and level), numbered
            // by sorting, not by a map (a million cells).
            struct Parent {
                std::uint64_t code;
                std::int32_t level;
                std::int32_t cell;
            };
            std::vector<Parent> parents(code.size());
            for (std::size_t i = 0; i < code.size(); ++i) {
                const CellKey<Dim> key = grid.keys().decode(code[i], level[i]);
                const CellKey<Dim> up = level[i] > 0 ? key.parent() : key;
                parents[i] = {grid.keys().code(up), up.level, static_cast<std::int32_t>(i)};
            }
            std::vector<std::uint64_t> parent_code(code.size());
            std::vector<int> parent_level(code.size());
            for (const Parent& p : parents) {
                parent_code[static_cast<std::size_t>(p.cell)] = p.code;
                parent_level[static_cast<std::size_t>(p.cell)] = p.level;
            }
            std::sort(parents.begin(), parents.end(), [](const Parent& a, const Parent& b) {
                return a.code != b.code ? a.code < b.code : a.level < b.level;
            });
            std::vector<std::uint64_t> group(code.size());
            std::uint64_t id = 0;
            for (std::size_t k = 0; k < parents.size(); ++k) {
                if (k > 0 && (parents[k].code != parents[k - 1].code ||
                              parents[k].level != parents[k - 1].level))
                    ++id;
                group[static_cast<std::size_t>(parents[k].cell)] = id;
            }
            std::vector<Parent>().swap(parents);
            const Agglomeration a = agglomerate(group, faces);
            if (static_cast<std::size_t>(a.coarse_count) == code.size()) break; // nothing to do
            std::vector<std::uint64_t> coarse_code(static_cast<std::size_t>(a.coarse_count));
            std::vector<int> coarse_level(static_cast<std::size_t>(a.coarse_count));
            for (std::size_t i = 0; i < code.size(); ++i) {
                coarse_code[static_cast<std::size_t>(a.parent[i])] = parent_code[i];
                coarse_level[static_cast<std::size_t>(a.parent[i])] = parent_level[i];
            }
            std::vector<std::array<std::int32_t, 2>> next_faces;
            for (const auto& [o, nbr] : faces)
                if (nbr >= 0 && a.parent[static_cast<std::size_t>(o)] !=
                                    a.parent[static_cast<std::size_t>(nbr)])
                    next_faces.push_back({a.parent[static_cast<std::size_t>(o)],
                                          a.parent[static_cast<std::size_t>(nbr)]});
            mesh.coarse_volume.push_back(sum_to_coarse(a, volume));
            mesh.parent.push_back(a.parent);
            volume = mesh.coarse_volume.back();
            summary.multigrid_cells.push_back(volume.size());
            code = std::move(coarse_code);
            level = std::move(coarse_level);
            coarse_faces = std::move(next_faces);
            faces = coarse_faces;
        }
    }

    log_stage("multigrid", start);
    for (double v : mesh.volume) summary.fluid_volume += v;
    summary.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    summary.peak_memory_bytes = peak_memory_bytes();
    if (united_out) *united_out = std::move(wet);
    return mesh;
}

void log_mesh_summary(const MeshSummary& s) {
    std::string levels;
    for (std::size_t l = 0; l < s.leaves_per_level.size(); ++l)
        if (s.leaves_per_level[l] > 0)
            levels += fmt::format("{}{}:{}", levels.empty() ? "" : " ", l, s.leaves_per_level[l]);
    spdlog::info("octree: {} leaves (level:count {})", s.leaves, levels);
    spdlog::info("cut cells {}, split {}, solid leaves removed {}, sliver films {} (their faces "
                 "made {} wall pieces)",
                 s.cut_leaves, s.split_leaves, s.solid_leaves, s.slivers, s.sliver_walls);
    spdlog::info("control volumes per multigrid level: {}", fmt::join(s.multigrid_cells, ", "));
    const double error = (s.fluid_volume + s.body_volume - s.box_volume) / s.box_volume;
    spdlog::info("fluid {:.12g} + body {:.12g} = box {:.12g} (relative error {:.2e})",
                 s.fluid_volume, s.body_volume, s.box_volume, error);
    const double cells =
        s.multigrid_cells.empty() ? 1.0 : static_cast<double>(s.multigrid_cells[0]);
    spdlog::info("{:.2f} s, {:.0f} cells/s, peak memory {:.0f} MB ({:.0f} bytes per cell)",
                 s.seconds, cells / s.seconds, static_cast<double>(s.peak_memory_bytes) / 1e6,
                 static_cast<double>(s.peak_memory_bytes) / cells);
}

template CartesianMesh<2> build_cut_cell_mesh(const Case&, const Surface<2>&, const MeshOptions&,
                                              MeshSummary&, Surface<2>*);
template CartesianMesh<3> build_cut_cell_mesh(const Case&, const Surface<3>&, const MeshOptions&,
                                              MeshSummary&, Surface<3>*);

} // namespace cartwheel
