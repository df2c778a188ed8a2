#include "remap/weights/swept_cells.hpp"

#include <algorithm>
#include <map>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace cartwheel {

namespace {

/// Accepted cells around `cell`, ring by ring (ring 1: face neighbours; ring r+1: their
/// unvisited face neighbours): `nearest` those of the first ring that has any; `wide` those of
/// that ring and the following ones until their volume reaches `min_volume` (or `max_rings`).
/// A cell with no accepted cell within `max_rings` rings looks on, up to 2 `max_rings`, for the
/// nearest ring that has one (a wide swept band: AGARD CT5 at 36 steps a cycle moves the
/// trailing edge 4.8 surface cells a step, and 16 cells of its first operator found nothing
/// within 4). Both sorted; empty if no ring within 2 `max_rings` has an accepted cell.
struct Rings {
    std::vector<std::int32_t> nearest, wide;
};

template <class Accept> Rings accepted_rings(const CellGraph& graph, std::int32_t cell,
                                             const Accept& accept, int max_rings,
                                             const std::vector<double>& volume, double min_volume) {
    std::vector<std::int32_t> visited{cell};
    std::vector<std::int32_t> ring{cell};
    std::vector<std::int32_t> next;
    Rings rings;
    double wide_volume = 0.0;
    for (int r = 0; r < 2 * max_rings && !ring.empty(); ++r) {
        if (r >= max_rings && !rings.wide.empty()) break;
        next.clear();
        for (std::int32_t c : ring)
            for (std::int32_t n : graph.neighbours(c))
                if (std::find(visited.begin(), visited.end(), n) == visited.end()) {
                    visited.push_back(n);
                    next.push_back(n);
                }
        const bool first = rings.wide.empty();
        for (std::int32_t n : next)
            if (accept(n)) {
                rings.wide.push_back(n);
                wide_volume += volume[static_cast<std::size_t>(n)];
                if (first) rings.nearest.push_back(n);
            }
        if (!rings.wide.empty() && wide_volume >= min_volume) break;
        ring.swap(next);
    }
    std::sort(rings.nearest.begin(), rings.nearest.end());
    std::sort(rings.wide.begin(), rings.wide.end());
    return rings;
}

/// Runs `body(index, out)` for every index in [0, count) in parallel chunks and concatenates
/// the chunks' outputs in index order (deterministic whatever the scheduling).
template <class Body> std::vector<Eigen::Triplet<double>>
chunked(std::size_t count, std::size_t& stranded, const Body& body) {
    constexpr std::size_t chunk = 256;
    const std::size_t chunks = (count + chunk - 1) / chunk;
    std::vector<std::vector<Eigen::Triplet<double>>> out(chunks);
    std::vector<std::size_t> lost(chunks, 0);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, chunks, 1),
                      [&](const tbb::blocked_range<std::size_t>& range) {
                          for (std::size_t k = range.begin(); k != range.end(); ++k)
                              for (std::size_t i = k * chunk; i < std::min(count, (k + 1) * chunk);
                                   ++i)
                                  if (!body(i, out[k])) ++lost[k];
                      });
    std::vector<Eigen::Triplet<double>> all;
    for (std::size_t k = 0; k < chunks; ++k) {
        all.insert(all.end(), out[k].begin(), out[k].end());
        stranded += lost[k];
    }
    return all;
}

} // namespace

template <int Dim> CellGraph face_graph(const CartesianMesh<Dim>& mesh) {
    const std::size_t n = mesh.cell_count();
    CellGraph g;
    g.start.assign(n + 1, 0);
    for (const auto& [owner, neighbour] : mesh.face_cells)
        if (neighbour >= 0) {
            ++g.start[static_cast<std::size_t>(owner) + 1];
            ++g.start[static_cast<std::size_t>(neighbour) + 1];
        }
    for (std::size_t i = 0; i < n; ++i) g.start[i + 1] += g.start[i];
    g.cells.resize(static_cast<std::size_t>(g.start[n]));
    std::vector<std::int64_t> fill(g.start.begin(), g.start.end() - 1);
    for (const auto& [owner, neighbour] : mesh.face_cells)
        if (neighbour >= 0) {
            g.cells[static_cast<std::size_t>(fill[static_cast<std::size_t>(owner)]++)] = neighbour;
            g.cells[static_cast<std::size_t>(fill[static_cast<std::size_t>(neighbour)]++)] = owner;
        }
    // Sorted, each neighbour once (a coarse cell meets a finer one through several sub-faces).
    std::vector<std::int64_t> start(n + 1, 0);
    std::size_t w = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const auto first = g.cells.begin() + g.start[i];
        const auto last = g.cells.begin() + g.start[i + 1];
        std::sort(first, last);
        const auto unique_end = std::unique(first, last);
        for (auto it = first; it != unique_end; ++it) g.cells[w++] = *it;
        start[i + 1] = static_cast<std::int64_t>(w);
    }
    g.cells.resize(w);
    g.start = std::move(start);
    return g;
}

template <int Dim>
SweptTransfers swept_transfers(const CartesianMesh<Dim>& from, const CartesianMesh<Dim>& to,
                               const std::vector<LeafGroup>& groups, const CellPools& pools,
                               SweptCellTreatment treatment, int max_rings, double debit_ratio) {
    SweptTransfers t;
    for (std::size_t i = 0; i < pools.from.size(); ++i)
        if (pools.from[i] == no_pool) t.vanishing.push_back(static_cast<std::int32_t>(i));
    for (std::size_t j = 0; j < pools.to.size(); ++j)
        if (pools.to[j] == no_pool) t.appearing.push_back(static_cast<std::int32_t>(j));
    const bool conservative = treatment == SweptCellTreatment::conservative;

    if (conservative && !t.vanishing.empty()) {
        const CellGraph graph = face_graph(from);
        const auto pooled = [&](std::int32_t c) {
            return pools.from[static_cast<std::size_t>(c)] != no_pool;
        };
        t.gifts = chunked(
            t.vanishing.size(), t.stranded_vanishing,
            [&](std::size_t k, std::vector<Eigen::Triplet<double>>& out) {
                const std::int32_t i = t.vanishing[k];
                std::vector<std::int32_t> targets;
                for (std::int32_t n :
                     accepted_rings(graph, i, pooled, max_rings, from.volume, 0.0).nearest) {
                    // n's partners at n+1: the n+1 cells of its pool.
                    const std::int64_t pool = pools.from[static_cast<std::size_t>(n)];
                    if (pool % 2 == 1) {
                        targets.push_back(static_cast<std::int32_t>(pool / 2));
                        continue;
                    }
                    const LeafGroup& g = groups[static_cast<std::size_t>(
                        pools.from_group[static_cast<std::size_t>(n)])];
                    for (std::int32_t j = g.to_first; j < g.to_end; ++j)
                        if (pools.to[static_cast<std::size_t>(j)] == pool) targets.push_back(j);
                }
                std::sort(targets.begin(), targets.end());
                targets.erase(std::unique(targets.begin(), targets.end()), targets.end());
                if (targets.empty()) return false;
                double total = 0.0;
                for (std::int32_t j : targets) total += to.volume[static_cast<std::size_t>(j)];
                const double w = from.volume[static_cast<std::size_t>(i)] / total;
                for (std::int32_t j : targets) out.emplace_back(j, i, w);
                return true;
            });
    }

    if (!t.appearing.empty()) {
        const CellGraph graph = face_graph(to);
        const auto pooled = [&](std::int32_t c) {
            return pools.to[static_cast<std::size_t>(c)] != no_pool;
        };
        // Sources only here; draw_appearing composes them in order.
        t.draws = chunked(t.appearing.size(), t.stranded_appearing,
                          [&](std::size_t k, std::vector<Eigen::Triplet<double>>& out) {
                              const std::int32_t j = t.appearing[k];
                              const double vj = to.volume[static_cast<std::size_t>(j)];
                              const Rings rings = accepted_rings(graph, j, pooled, max_rings,
                                                                 to.volume, debit_ratio * vj);
                              for (std::int32_t m : conservative ? rings.wide : rings.nearest)
                                  out.emplace_back(j, m, to.volume[static_cast<std::size_t>(m)]);
                              return !rings.nearest.empty();
                          });
    }
    return t;
}

std::vector<std::pair<std::int32_t, SparseRow>>
draw_appearing(const SweptTransfers& t, const Eigen::SparseMatrix<double, Eigen::RowMajor>& w0,
               const std::vector<double>& to_volume, SweptCellTreatment treatment) {
    const bool conservative = treatment == SweptCellTreatment::conservative;
    std::map<std::int32_t, SparseRow> changed;
    const auto row_of = [&](std::int32_t m) {
        if (const auto it = changed.find(m); it != changed.end()) return it->second;
        SparseRow row;
        for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(w0, m); it; ++it)
            row.emplace_back(static_cast<std::int32_t>(it.col()), it.value());
        return row;
    };
    for (std::size_t first = 0; first < t.draws.size();) {
        const std::int32_t j = t.draws[first].row();
        std::size_t last = first;
        double sources = 0.0;
        while (last < t.draws.size() && t.draws[last].row() == j)
            sources += t.draws[last++].value();
        const double vj = to_volume[static_cast<std::size_t>(j)];
        // Conservative: the content of the sources spreads over them and j alike.
        const double denominator = conservative ? sources + vj : sources;
        SparseRow drawn;
        for (std::size_t k = first; k < last; ++k) {
            const double f = t.draws[k].value() / denominator;
            for (const auto& [c, w] : row_of(t.draws[k].col())) drawn.emplace_back(c, f * w);
        }
        std::stable_sort(drawn.begin(), drawn.end(),
                         [](const auto& a, const auto& b) { return a.first < b.first; });
        SparseRow merged;
        for (const auto& [c, w] : drawn)
            if (!merged.empty() && merged.back().first == c)
                merged.back().second += w;
            else
                merged.emplace_back(c, w);
        changed[j] = std::move(merged);
        if (conservative) {
            const double keep = sources / denominator;
            for (std::size_t k = first; k < last; ++k) {
                SparseRow row = row_of(t.draws[k].col());
                for (auto& entry : row) entry.second *= keep;
                changed[t.draws[k].col()] = std::move(row);
            }
        }
        first = last;
    }
    return {changed.begin(), changed.end()};
}

template CellGraph face_graph(const CartesianMesh<2>&);
template CellGraph face_graph(const CartesianMesh<3>&);
template SweptTransfers swept_transfers(const CartesianMesh<2>&, const CartesianMesh<2>&,
                                        const std::vector<LeafGroup>&, const CellPools&,
                                        SweptCellTreatment, int, double);
template SweptTransfers swept_transfers(const CartesianMesh<3>&, const CartesianMesh<3>&,
                                        const std::vector<LeafGroup>&, const CellPools&,
                                        SweptCellTreatment, int, double);

} // namespace cartwheel
