#include "common/mesh/mesh_difference.hpp"

#include "common/core/error.hpp"
#include "common/io/container.hpp"
#include "common/mesh/geometry_residuals.hpp"
#include "common/mesh/mesh_content_id.hpp"

#include <algorithm>
#include <cstring>
#include <fstream>
#include <limits>
#include <numeric>
#include <tuple>
#include <unordered_map>

#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <zlib.h>

namespace cartwheel {

namespace fs = std::filesystem;

namespace {

/// The image of an index that has none: never a valid index nor a domain-face code.
constexpr std::int32_t no_image = std::numeric_limits<std::int32_t>::min();
/// Rows per parallel task when copying runs.
constexpr std::size_t piece_rows = 1u << 15;

template <class T> bool same_bits(const T& a, const T& b) {
    static_assert(std::is_trivially_copyable_v<T>);
    return std::memcmp(&a, &b, sizeof(T)) == 0;
}

/// `i` through `map` (no_image outside it or without an image).
std::int32_t image(const std::vector<std::int32_t>& map, std::int32_t i) {
    return i >= 0 && static_cast<std::size_t>(i) < map.size() ? map[static_cast<std::size_t>(i)]
                                                              : no_image;
}

std::size_t step_rows(const std::vector<CopyRun>& runs) {
    std::size_t n = 0;
    for (const CopyRun& r : runs) n += r.count;
    return n;
}

std::size_t literal_count(const std::vector<CopyRun>& runs) {
    std::size_t n = 0;
    for (const CopyRun& r : runs)
        if (r.base_first < 0) n += r.count;
    return n;
}

/// Merges neighbouring literal runs and neighbouring contiguous copies; drops empty runs.
std::vector<CopyRun> normalised(const std::vector<CopyRun>& runs) {
    std::vector<CopyRun> out;
    for (CopyRun r : runs) {
        if (r.count == 0) continue;
        if (r.base_first < 0) r.base_first = -1;
        if (!out.empty()) {
            CopyRun& last = out.back();
            const bool both_literal = last.base_first < 0 && r.base_first < 0;
            const bool contiguous =
                last.base_first >= 0 && r.base_first >= 0 &&
                std::int64_t{last.base_first} + last.count == std::int64_t{r.base_first};
            if (both_literal || contiguous) {
                last.count += r.count;
                continue;
            }
        }
        out.push_back(r);
    }
    return out;
}

/// Runs of a table from `match[s]`, the base row equal (translated) to step row s or -1.
/// Copies that cost more than their rows (a run is 8 bytes) become literal.
std::vector<CopyRun> runs_from_matches(const std::vector<std::int32_t>& match,
                                       std::size_t row_bytes) {
    std::vector<CopyRun> runs;
    for (std::size_t s = 0; s < match.size(); ++s) {
        const std::int32_t b = match[s] >= 0 ? match[s] : -1;
        if (!runs.empty()) {
            CopyRun& last = runs.back();
            if ((b < 0 && last.base_first < 0) ||
                (b >= 0 && last.base_first >= 0 &&
                 std::int64_t{last.base_first} + last.count == std::int64_t{b})) {
                ++last.count;
                continue;
            }
        }
        runs.push_back({1, b});
    }
    for (CopyRun& r : runs)
        if (r.base_first >= 0 && r.count * row_bytes <= sizeof(CopyRun)) r.base_first = -1;
    return normalised(runs);
}

/// Base row -> step row of the rows the runs copy (no_image for the others).
std::vector<std::int32_t> copy_map(const std::vector<CopyRun>& runs, std::size_t base_rows) {
    std::vector<std::int32_t> map(base_rows, no_image);
    std::size_t s = 0;
    for (const CopyRun& r : runs) {
        if (r.base_first >= 0)
            for (std::uint32_t i = 0; i < r.count; ++i)
                map[static_cast<std::size_t>(r.base_first) + i] = static_cast<std::int32_t>(s + i);
        s += r.count;
    }
    return map;
}

/// Step row -> base row it was copied from (-1 for literal rows).
std::vector<std::int32_t> copied_from(const std::vector<CopyRun>& runs) {
    std::vector<std::int32_t> from(step_rows(runs), -1);
    std::size_t s = 0;
    for (const CopyRun& r : runs) {
        if (r.base_first >= 0)
            for (std::uint32_t i = 0; i < r.count; ++i)
                from[s + i] = r.base_first + static_cast<std::int32_t>(i);
        s += r.count;
    }
    return from;
}

/// Calls `append(step_first, count)` for every literal run, in order.
template <class F> void for_literal_runs(const std::vector<CopyRun>& runs, F&& append) {
    std::size_t s = 0;
    for (const CopyRun& r : runs) {
        if (r.base_first < 0) append(s, std::size_t{r.count});
        s += r.count;
    }
}

/// Appends step rows [first, first + n) of `from` to `to`.
template <class T>
void append_rows(std::vector<T>& to, const std::vector<T>& from, std::size_t first, std::size_t n) {
    to.insert(to.end(), from.begin() + static_cast<std::ptrdiff_t>(first),
              from.begin() + static_cast<std::ptrdiff_t>(first + n));
}

/// A piece of a run for parallel assembly: step rows [step_first, step_first + count) come
/// from base rows from base_first (>= 0) or literal rows from literal_first.
struct Piece {
    std::size_t step_first, count, literal_first;
    std::int64_t base_first;
};

/// Validates `runs` against the table sizes and cuts them into pieces. Throws
/// std::invalid_argument naming the table.
std::vector<Piece> pieces_of(const std::vector<CopyRun>& runs, std::size_t base_rows,
                             std::size_t literal_rows, const char* table) {
    std::vector<Piece> out;
    std::size_t s = 0, l = 0;
    for (const CopyRun& r : runs) {
        if (r.base_first >= 0 &&
            std::uint64_t{static_cast<std::uint32_t>(r.base_first)} + r.count > base_rows)
            throw std::invalid_argument(
                fmt::format("{} runs copy base rows past the base's {}", table, base_rows));
        for (std::size_t done = 0; done < r.count; done += piece_rows) {
            const std::size_t n = std::min<std::size_t>(piece_rows, r.count - done);
            out.push_back({s + done, n, l + done,
                           r.base_first >= 0
                               ? std::int64_t{r.base_first} + static_cast<std::int64_t>(done)
                               : -1});
        }
        s += r.count;
        if (r.base_first < 0) l += r.count;
    }
    if (l != literal_rows)
        throw std::invalid_argument(
            fmt::format("{} runs name {} literal rows, {} stored", table, l, literal_rows));
    if (s > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
        throw std::invalid_argument(fmt::format("{} runs: too many rows", table));
    return out;
}

std::size_t total_rows(const std::vector<Piece>& pieces) {
    return pieces.empty() ? 0 : pieces.back().step_first + pieces.back().count;
}

/// Runs `f(piece)` over the pieces in parallel.
template <class F> void for_pieces(const std::vector<Piece>& pieces, F&& f) {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, pieces.size()), [&](const auto& range) {
        for (std::size_t i = range.begin(); i != range.end(); ++i) f(pieces[i]);
    });
}

/// out[piece] = base or literal rows, untranslated.
template <class T> void copy_column(std::vector<T>& out, const std::vector<T>& base,
                                    const std::vector<T>& literal, const Piece& p) {
    const auto* from = p.base_first >= 0
                           ? base.data() + p.base_first
                           : literal.data() + static_cast<std::ptrdiff_t>(p.literal_first);
    std::copy_n(from, p.count, out.data() + static_cast<std::ptrdiff_t>(p.step_first));
}

template <class T>
void check_literal_size(const std::vector<T>& column, std::size_t n, const char* name) {
    if (column.size() != n)
        throw std::invalid_argument(
            fmt::format("literal {} rows: {} stored, {} expected", name, column.size(), n));
}

/// Cell keys in order: (morton, level, region).
template <int Dim> auto cell_key(const CartesianMesh<Dim>& m, std::size_t i) {
    return std::make_tuple(m.morton[i], m.level[i], m.region[i]);
}

/// Cell indices in key order (the identity when the mesh is already sorted, as the mesher
/// writes it; equal keys keep their order).
template <int Dim> std::vector<std::int32_t> key_order(const CartesianMesh<Dim>& m) {
    const std::size_t n = m.cell_count();
    std::vector<std::int32_t> order(n);
    std::iota(order.begin(), order.end(), 0);
    bool sorted = true;
    for (std::size_t i = 1; i < n && sorted; ++i) sorted = !(cell_key(m, i) < cell_key(m, i - 1));
    if (!sorted)
        std::stable_sort(order.begin(), order.end(), [&](std::int32_t a, std::int32_t b) {
            return cell_key(m, static_cast<std::size_t>(a)) <
                   cell_key(m, static_cast<std::size_t>(b));
        });
    return order;
}

/// The twins of the cells of two meshes: equal keys, matched in order.
struct CellTwins {
    std::vector<std::int32_t> base_to_step; ///< no_image without a twin
    std::vector<std::int32_t> step_to_base; ///< -1 without a twin
};

template <int Dim>
CellTwins cell_twins(const CartesianMesh<Dim>& base, const CartesianMesh<Dim>& step) {
    const std::vector<std::int32_t> bo = key_order(base), so = key_order(step);
    CellTwins t{std::vector<std::int32_t>(base.cell_count(), no_image),
                std::vector<std::int32_t>(step.cell_count(), -1)};
    std::size_t i = 0, j = 0;
    while (i < bo.size() && j < so.size()) {
        const auto b = static_cast<std::size_t>(bo[i]), s = static_cast<std::size_t>(so[j]);
        const auto kb = cell_key(base, b), ks = cell_key(step, s);
        if (kb < ks) {
            ++i;
        } else if (ks < kb) {
            ++j;
        } else {
            t.base_to_step[b] = static_cast<std::int32_t>(s);
            t.step_to_base[s] = static_cast<std::int32_t>(b);
            ++i;
            ++j;
        }
    }
    return t;
}

/// Rows of a table grouped by the cell they belong to (compressed rows, counting sort).
struct RowsByCell {
    std::vector<std::int32_t> first; ///< size cells + 1
    std::vector<std::int32_t> rows;
    template <class F> void for_each(std::int32_t cell, F&& f) const {
        for (std::int32_t k = first[static_cast<std::size_t>(cell)];
             k < first[static_cast<std::size_t>(cell) + 1]; ++k)
            if (f(rows[static_cast<std::size_t>(k)])) return;
    }
};

template <class CellOf> RowsByCell rows_by_cell(std::size_t cells, std::size_t n, CellOf cell_of) {
    RowsByCell g;
    g.first.assign(cells + 1, 0);
    for (std::size_t r = 0; r < n; ++r) {
        const std::int32_t c = cell_of(r);
        if (c >= 0 && static_cast<std::size_t>(c) < cells)
            ++g.first[static_cast<std::size_t>(c) + 1];
    }
    std::partial_sum(g.first.begin(), g.first.end(), g.first.begin());
    g.rows.resize(static_cast<std::size_t>(g.first.back()));
    std::vector<std::int32_t> next(g.first.begin(), g.first.end() - 1);
    for (std::size_t r = 0; r < n; ++r) {
        const std::int32_t c = cell_of(r);
        if (c >= 0 && static_cast<std::size_t>(c) < cells)
            g.rows[static_cast<std::size_t>(next[static_cast<std::size_t>(c)]++)] =
                static_cast<std::int32_t>(r);
    }
    return g;
}

/// `f(s)` for every s in [0, n), in parallel.
template <class F> void parallel_rows(std::size_t n, F&& f) {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 4096), [&](const auto& range) {
        for (std::size_t s = range.begin(); s != range.end(); ++s) f(s);
    });
}

template <class Key> struct BitsHash {
    std::size_t operator()(const Key& k) const {
        std::uint64_t h = 1469598103934665603ull;
        for (auto x : k) {
            h ^= static_cast<std::uint64_t>(x);
            h *= 1099511628211ull;
            h ^= h >> 29;
        }
        return static_cast<std::size_t>(h);
    }
};

/// Matches rows by exact content: `key_of_base(b)` and `key_of_step(s)` give comparable keys;
/// a step row prefers the base row after the previous match (longer runs).
template <class Key, class BaseKey, class StepKey>
std::vector<std::int32_t> match_by_content(std::size_t base_rows, std::size_t step_rows_,
                                           BaseKey key_of_base, StepKey key_of_step) {
    std::unordered_map<Key, std::int32_t, BitsHash<Key>> index;
    index.reserve(base_rows);
    for (std::size_t b = 0; b < base_rows; ++b)
        index.emplace(key_of_base(b), static_cast<std::int32_t>(b));
    std::vector<std::int32_t> match(step_rows_, -1);
    for (std::size_t s = 0; s < step_rows_; ++s) {
        const Key k = key_of_step(s);
        if (s > 0 && match[s - 1] >= 0) {
            const auto next = static_cast<std::size_t>(match[s - 1]) + 1;
            if (next < base_rows && key_of_base(next) == k) {
                match[s] = static_cast<std::int32_t>(next);
                continue;
            }
        }
        if (auto it = index.find(k); it != index.end()) match[s] = it->second;
    }
    return match;
}

template <int Dim> std::array<std::uint64_t, Dim> vertex_bits(const Vec<Dim>& v) {
    std::array<std::uint64_t, Dim> bits;
    for (int k = 0; k < Dim; ++k) std::memcpy(&bits[static_cast<std::size_t>(k)], &v[k], 8);
    return bits;
}

template <int Dim> std::array<std::int32_t, Dim + 1>
facet_key(const typename Surface<Dim>::Facet& f, std::int32_t component) {
    std::array<std::int32_t, Dim + 1> key;
    std::copy(f.begin(), f.end(), key.begin());
    key[Dim] = component;
    return key;
}

/// How the literal rows are encoded (metadata `encoding`): geometry as residuals against the
/// keys' prediction (geometry_residuals.hpp), sections packed as below. A file of another
/// encoding is refused, to be rebuilt.
constexpr const char* literal_encoding = "residuals-1";

/// zlib's level for the literal sections: 6 (zlib's default) stores the quickstart's largest
/// RM-1 difference (canards 30 deg from the base) in 13.5 MB instead of level 1's 14.7 MB
/// (6.2% -> 5.7% of the full mesh) at no measurable cost in the mesher's wall time (about
/// 11 s a step on one thread); level 9 saves 1% more for 5 s.
constexpr int deflate_level = 6;

/// A literal section as stored: u64 size, u64 element size, then the bytes transposed by
/// element (byte k of every element together: the exponents and high mantissa bytes of
/// neighbouring centroids are alike) and deflated. About a third of the raw size.
std::vector<std::byte> pack(std::span<const std::byte> data, std::size_t element) {
    if (element < 2 || data.size() % element != 0) element = 1;
    const std::size_t n = data.size() / element;
    std::vector<std::byte> planes(data.size());
    for (std::size_t k = 0; k < element; ++k)
        for (std::size_t i = 0; i < n; ++i) planes[k * n + i] = data[i * element + k];
    uLongf bound = compressBound(static_cast<uLong>(data.size()));
    std::vector<std::byte> out(16 + bound);
    const std::uint64_t header[2] = {data.size(), element};
    std::memcpy(out.data(), header, 16);
    if (compress2(reinterpret_cast<Bytef*>(out.data() + 16), &bound,
                  reinterpret_cast<const Bytef*>(planes.data()), static_cast<uLong>(planes.size()),
                  deflate_level) != Z_OK)
        throw std::runtime_error("mesh difference: zlib could not compress a section");
    out.resize(16 + bound);
    return out;
}

/// Inverse of pack; `where` names the file and section in errors.
std::vector<std::byte> unpack(const std::vector<std::byte>& packed, const std::string& where) {
    std::uint64_t header[2] = {0, 0};
    if (packed.size() < 16) throw InputError(where + ": compressed section too short");
    std::memcpy(header, packed.data(), 16);
    const std::uint64_t size = header[0], element = header[1];
    if (element < 1 || size % element != 0 || size > (std::uint64_t{1} << 40))
        throw InputError(where + ": invalid compressed section header");
    std::vector<std::byte> planes(size);
    uLongf length = static_cast<uLongf>(size);
    if (uncompress(reinterpret_cast<Bytef*>(planes.data()), &length,
                   reinterpret_cast<const Bytef*>(packed.data() + 16),
                   static_cast<uLong>(packed.size() - 16)) != Z_OK ||
        length != size)
        throw InputError(where + ": corrupt compressed section");
    const std::size_t n = size / element;
    std::vector<std::byte> out(size);
    for (std::size_t k = 0; k < element; ++k)
        for (std::size_t i = 0; i < n; ++i) out[i * element + k] = planes[k * n + i];
    return out;
}

std::string hex_id(std::uint64_t id) { return fmt::format("{:016x}", id); }

std::uint64_t parse_hex_id(const ContainerReader& r, const std::string& key) {
    const std::string text = r.metadata(key);
    std::uint64_t value = 0;
    bool ok = text.size() == 16;
    for (char c : text) {
        int digit = c >= '0' && c <= '9' ? c - '0' : c >= 'a' && c <= 'f' ? c - 'a' + 10 : -1;
        if (digit < 0) ok = false;
        value = value * 16 + static_cast<std::uint64_t>(digit < 0 ? 0 : digit);
    }
    if (!ok)
        throw InputError(
            fmt::format("{}: missing or invalid '{}' metadata", r.path().string(), key));
    return value;
}

/// The kind a file's header names, or `mesh` if it cannot be read (the mesh reader then
/// reports why, naming the file).
ContainerKind peek_kind(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::array<char, 16> head{};
    if (!in.read(head.data(), head.size()) || std::memcmp(head.data(), "CARTWHL", 8) != 0)
        return ContainerKind::mesh;
    std::uint32_t kind = 0;
    std::memcpy(&kind, head.data() + 12, sizeof kind);
    return kind == static_cast<std::uint32_t>(ContainerKind::mesh_difference)
               ? ContainerKind::mesh_difference
               : ContainerKind::mesh;
}

} // namespace

template <int Dim> MeshShape mesh_shape(const CartesianMesh<Dim>& m) {
    MeshShape s{m.cell_count(),
                m.face_count(),
                m.wall_count(),
                m.wetted_surface.vertices.size(),
                m.wetted_surface.facets.size(),
                {}};
    for (const auto& c : m.coarse_volume) s.coarse_cells.push_back(c.size());
    return s;
}

template <int Dim> std::size_t MeshDifference<Dim>::literal_rows() const {
    const CartesianMesh<Dim>& l = literal;
    std::size_t n = l.cell_count() + l.face_count() + l.wall_count() +
                    l.wetted_surface.vertices.size() + l.wetted_surface.facets.size();
    for (const auto& p : l.parent) n += p.size();
    for (const auto& c : l.coarse_volume) n += c.size();
    return n;
}

template <int Dim> std::size_t MeshDifference<Dim>::run_count() const {
    std::size_t n = cells.size() + faces.size() + walls.size() + vertices.size() + facets.size();
    for (const auto& r : parent) n += r.size();
    for (const auto& r : coarse_volume) n += r.size();
    return n;
}

template <int Dim> MeshDifference<Dim> make_difference(const CartesianMesh<Dim>& base,
                                                       const CartesianMesh<Dim>& step) {
    for (const auto* m : {&base, &step})
        if (const std::string problem = check_mesh(*m); !problem.empty())
            throw std::invalid_argument(fmt::format("make_difference: the {} mesh: {}",
                                                    m == &base ? "base" : "step", problem));
    MeshDifference<Dim> d;
    d.base = mesh_shape(base);
    CartesianMesh<Dim>& lit = d.literal;
    lit.lo = step.lo;
    lit.hi = step.hi;
    lit.root_cells = step.root_cells;
    lit.components = step.components;
    lit.wetted_surface.components = step.wetted_surface.components;
    lit.case_name = step.case_name;
    lit.step = step.step;
    lit.time_s = step.time_s;

    // Cells: twins by key, copied where every value is equal.
    const CellTwins twins = cell_twins(base, step);
    {
        std::vector<std::int32_t> match(step.cell_count(), -1);
        parallel_rows(step.cell_count(), [&](std::size_t s) {
            const std::int32_t b = twins.step_to_base[s];
            if (b < 0) return;
            const auto i = static_cast<std::size_t>(b);
            if (same_bits(base.flags[i], step.flags[s]) &&
                same_bits(base.volume[i], step.volume[s]) &&
                same_bits(base.centroid[i], step.centroid[s]))
                match[s] = b;
        });
        d.cells = runs_from_matches(match, 11 + sizeof(double) + sizeof(Coords<Dim>));
        for_literal_runs(d.cells, [&](std::size_t first, std::size_t n) {
            append_rows(lit.morton, step.morton, first, n);
            append_rows(lit.level, step.level, first, n);
            append_rows(lit.region, step.region, first, n);
            append_rows(lit.flags, step.flags, first, n);
            append_rows(lit.volume, step.volume, first, n);
            append_rows(lit.centroid, step.centroid, first, n);
        });
    }
    const auto& to_step = twins.base_to_step;

    // Faces: among the base faces of the owner's twin, the one equal once translated.
    {
        const RowsByCell by_owner =
            rows_by_cell(base.cell_count(), base.face_count(),
                         [&](std::size_t f) { return base.face_cells[f][0]; });
        std::vector<std::int32_t> match(step.face_count(), -1);
        parallel_rows(step.face_count(), [&](std::size_t s) {
            const std::int32_t b_owner =
                twins.step_to_base[static_cast<std::size_t>(step.face_cells[s][0])];
            if (b_owner < 0) return;
            by_owner.for_each(b_owner, [&](std::int32_t f) {
                const auto i = static_cast<std::size_t>(f);
                const std::int32_t nb = base.face_cells[i][1];
                const std::int32_t translated = nb < 0 ? nb : image(to_step, nb);
                if (translated == step.face_cells[s][1] && base.face_axis[i] == step.face_axis[s] &&
                    same_bits(base.face_area[i], step.face_area[s]) &&
                    same_bits(base.face_centroid[i], step.face_centroid[s])) {
                    match[s] = f;
                    return true;
                }
                return false;
            });
        });
        d.faces = runs_from_matches(match, 9 + sizeof(double) + sizeof(Coords<Dim>));
        for_literal_runs(d.faces, [&](std::size_t first, std::size_t n) {
            append_rows(lit.face_cells, step.face_cells, first, n);
            append_rows(lit.face_axis, step.face_axis, first, n);
            append_rows(lit.face_area, step.face_area, first, n);
            append_rows(lit.face_centroid, step.face_centroid, first, n);
        });
    }

    // Walls: among the base walls of the cell's twin.
    {
        const RowsByCell by_cell = rows_by_cell(base.cell_count(), base.wall_count(),
                                                [&](std::size_t w) { return base.wall_cell[w]; });
        std::vector<std::int32_t> match(step.wall_count(), -1);
        parallel_rows(step.wall_count(), [&](std::size_t s) {
            const std::int32_t b_cell =
                twins.step_to_base[static_cast<std::size_t>(step.wall_cell[s])];
            if (b_cell < 0) return;
            by_cell.for_each(b_cell, [&](std::int32_t w) {
                const auto i = static_cast<std::size_t>(w);
                if (base.wall_component[i] == step.wall_component[s] &&
                    same_bits(base.wall_area[i], step.wall_area[s]) &&
                    same_bits(base.wall_centroid[i], step.wall_centroid[s])) {
                    match[s] = w;
                    return true;
                }
                return false;
            });
        });
        d.walls = runs_from_matches(match, 8 + 2 * sizeof(Coords<Dim>));
        for_literal_runs(d.walls, [&](std::size_t first, std::size_t n) {
            append_rows(lit.wall_cell, step.wall_cell, first, n);
            append_rows(lit.wall_component, step.wall_component, first, n);
            append_rows(lit.wall_area, step.wall_area, first, n);
            append_rows(lit.wall_centroid, step.wall_centroid, first, n);
        });
    }

    // Multigrid: level k+1 coarse cells through the base parent of their first child with a
    // twin; parents of level-k cells translated through the coarse copies.
    {
        std::vector<std::int32_t> fine_to_base = twins.step_to_base; // level k: step -> base
        const std::size_t levels = step.parent.size();
        d.coarse_volume.resize(levels);
        d.parent.resize(levels);
        lit.coarse_volume.resize(levels);
        lit.parent.resize(levels);
        for (std::size_t k = 0; k < levels; ++k) {
            const bool in_base = k < base.parent.size();
            const std::vector<double>& coarse = step.coarse_volume[k];
            std::vector<std::int32_t> match(coarse.size(), -1);
            if (in_base) {
                std::vector<char> seen(coarse.size(), 0);
                for (std::size_t i = 0; i < step.parent[k].size(); ++i) {
                    const auto c = static_cast<std::size_t>(step.parent[k][i]);
                    if (seen[c] || fine_to_base[i] < 0) continue;
                    seen[c] = 1;
                    const std::int32_t b =
                        base.parent[k][static_cast<std::size_t>(fine_to_base[i])];
                    if (same_bits(base.coarse_volume[k][static_cast<std::size_t>(b)], coarse[c]))
                        match[c] = b;
                }
            }
            d.coarse_volume[k] = runs_from_matches(match, sizeof(double));
            const std::vector<std::int32_t> up =
                copy_map(d.coarse_volume[k], in_base ? base.coarse_volume[k].size() : 0);

            std::vector<std::int32_t> parent_match(step.parent[k].size(), -1);
            if (in_base)
                parallel_rows(parent_match.size(), [&](std::size_t i) {
                    const std::int32_t b = fine_to_base[i];
                    if (b >= 0 &&
                        image(up, base.parent[k][static_cast<std::size_t>(b)]) == step.parent[k][i])
                        parent_match[i] = b;
                });
            d.parent[k] = runs_from_matches(parent_match, sizeof(std::int32_t));

            for_literal_runs(d.coarse_volume[k], [&](std::size_t first, std::size_t n) {
                append_rows(lit.coarse_volume[k], coarse, first, n);
            });
            for_literal_runs(d.parent[k], [&](std::size_t first, std::size_t n) {
                append_rows(lit.parent[k], step.parent[k], first, n);
            });
            fine_to_base = copied_from(d.coarse_volume[k]);
        }
    }

    // Wetted surface: vertices by exact coordinates, facets by translated content.
    {
        const Surface<Dim>& bs = base.wetted_surface;
        const Surface<Dim>& ss = step.wetted_surface;
        using VKey = std::array<std::uint64_t, Dim>;
        d.vertices =
            runs_from_matches(match_by_content<VKey>(
                                  bs.vertices.size(), ss.vertices.size(),
                                  [&](std::size_t b) { return vertex_bits<Dim>(bs.vertices[b]); },
                                  [&](std::size_t s) { return vertex_bits<Dim>(ss.vertices[s]); }),
                              sizeof(Coords<Dim>));
        const std::vector<std::int32_t> v_map = copy_map(d.vertices, bs.vertices.size());
        using FKey = std::array<std::int32_t, Dim + 1>;
        d.facets = runs_from_matches(
            match_by_content<FKey>(
                bs.facets.size(), ss.facets.size(),
                [&](std::size_t b) {
                    typename Surface<Dim>::Facet f = bs.facets[b];
                    for (auto& v : f) v = image(v_map, v);
                    return facet_key<Dim>(f, bs.facet_component[b]);
                },
                [&](std::size_t s) { return facet_key<Dim>(ss.facets[s], ss.facet_component[s]); }),
            (Dim + 1) * sizeof(std::int32_t));
        Surface<Dim>& ls = lit.wetted_surface;
        for_literal_runs(d.vertices, [&](std::size_t first, std::size_t n) {
            append_rows(ls.vertices, ss.vertices, first, n);
        });
        for_literal_runs(d.facets, [&](std::size_t first, std::size_t n) {
            append_rows(ls.facets, ss.facets, first, n);
            append_rows(ls.facet_component, ss.facet_component, first, n);
        });
    }
    toggle_cell_residuals(lit);
    toggle_face_wall_residuals(lit, step);
    d.step_content_id = mesh_content_id(step);
    return d;
}

template <int Dim>
CartesianMesh<Dim> apply_difference(const CartesianMesh<Dim>& base, const MeshDifference<Dim>& d) {
    const MeshShape shape = mesh_shape(base);
    if (!(shape == d.base))
        throw std::invalid_argument(fmt::format(
            "the base mesh ({} cells, {} faces, {} coarse levels) is not the one the difference "
            "was made against ({} cells, {} faces, {} coarse levels)",
            shape.cells, shape.faces, shape.coarse_cells.size(), d.base.cells, d.base.faces,
            d.base.coarse_cells.size()));
    // The literal rows with their geometry decoded (geometry_residuals.hpp): cells first,
    // then faces and walls against the assembled cells.
    CartesianMesh<Dim> lit = d.literal;
    toggle_cell_residuals(lit);
    CartesianMesh<Dim> m;
    m.lo = lit.lo;
    m.hi = lit.hi;
    m.root_cells = lit.root_cells;
    m.components = lit.components;
    m.wetted_surface.components = lit.wetted_surface.components;
    m.case_name = lit.case_name;
    m.step = lit.step;
    m.time_s = lit.time_s;

    // Cells.
    {
        const std::size_t nl = literal_count(d.cells);
        check_literal_size(lit.morton, nl, "cell");
        check_literal_size(lit.level, nl, "cell");
        check_literal_size(lit.region, nl, "cell");
        check_literal_size(lit.flags, nl, "cell");
        check_literal_size(lit.volume, nl, "cell");
        check_literal_size(lit.centroid, nl, "cell");
        const std::vector<Piece> pieces = pieces_of(d.cells, base.cell_count(), nl, "cell");
        const std::size_t n = total_rows(pieces);
        m.morton.resize(n);
        m.level.resize(n);
        m.region.resize(n);
        m.flags.resize(n);
        m.volume.resize(n);
        m.centroid.resize(n);
        for_pieces(pieces, [&](const Piece& p) {
            copy_column(m.morton, base.morton, lit.morton, p);
            copy_column(m.level, base.level, lit.level, p);
            copy_column(m.region, base.region, lit.region, p);
            copy_column(m.flags, base.flags, lit.flags, p);
            copy_column(m.volume, base.volume, lit.volume, p);
            copy_column(m.centroid, base.centroid, lit.centroid, p);
        });
    }
    const std::vector<std::int32_t> to_step = cell_twins(base, m).base_to_step;
    toggle_face_wall_residuals(lit, m);

    // Faces, their cells translated.
    {
        const std::size_t nl = literal_count(d.faces);
        check_literal_size(lit.face_cells, nl, "face");
        check_literal_size(lit.face_axis, nl, "face");
        check_literal_size(lit.face_area, nl, "face");
        check_literal_size(lit.face_centroid, nl, "face");
        const std::vector<Piece> pieces = pieces_of(d.faces, base.face_count(), nl, "face");
        const std::size_t n = total_rows(pieces);
        m.face_cells.resize(n);
        m.face_axis.resize(n);
        m.face_area.resize(n);
        m.face_centroid.resize(n);
        for_pieces(pieces, [&](const Piece& p) {
            copy_column(m.face_cells, base.face_cells, lit.face_cells, p);
            copy_column(m.face_axis, base.face_axis, lit.face_axis, p);
            copy_column(m.face_area, base.face_area, lit.face_area, p);
            copy_column(m.face_centroid, base.face_centroid, lit.face_centroid, p);
            if (p.base_first >= 0)
                for (std::size_t s = p.step_first; s < p.step_first + p.count; ++s) {
                    auto& [owner, neighbour] = m.face_cells[s];
                    owner = image(to_step, owner);
                    if (neighbour >= 0) neighbour = image(to_step, neighbour);
                }
        });
    }

    // Walls.
    {
        const std::size_t nl = literal_count(d.walls);
        check_literal_size(lit.wall_cell, nl, "wall");
        check_literal_size(lit.wall_component, nl, "wall");
        check_literal_size(lit.wall_area, nl, "wall");
        check_literal_size(lit.wall_centroid, nl, "wall");
        const std::vector<Piece> pieces = pieces_of(d.walls, base.wall_count(), nl, "wall");
        const std::size_t n = total_rows(pieces);
        m.wall_cell.resize(n);
        m.wall_component.resize(n);
        m.wall_area.resize(n);
        m.wall_centroid.resize(n);
        for_pieces(pieces, [&](const Piece& p) {
            copy_column(m.wall_cell, base.wall_cell, lit.wall_cell, p);
            copy_column(m.wall_component, base.wall_component, lit.wall_component, p);
            copy_column(m.wall_area, base.wall_area, lit.wall_area, p);
            copy_column(m.wall_centroid, base.wall_centroid, lit.wall_centroid, p);
            if (p.base_first >= 0)
                for (std::size_t s = p.step_first; s < p.step_first + p.count; ++s)
                    m.wall_cell[s] = image(to_step, m.wall_cell[s]);
        });
    }

    // Multigrid levels.
    {
        const std::size_t levels = d.coarse_volume.size();
        if (d.parent.size() != levels || lit.parent.size() != levels ||
            lit.coarse_volume.size() != levels)
            throw std::invalid_argument("multigrid runs and literal levels disagree");
        m.parent.resize(levels);
        m.coarse_volume.resize(levels);
        static const std::vector<double> no_volumes;
        static const std::vector<std::int32_t> no_parents;
        for (std::size_t k = 0; k < levels; ++k) {
            const bool in_base = k < base.parent.size();
            const auto& base_volume = in_base ? base.coarse_volume[k] : no_volumes;
            const auto& base_parent = in_base ? base.parent[k] : no_parents;
            const std::string level = fmt::format("multigrid level {}", k + 1);
            const std::vector<Piece> vp = pieces_of(d.coarse_volume[k], base_volume.size(),
                                                    lit.coarse_volume[k].size(), level.c_str());
            m.coarse_volume[k].resize(total_rows(vp));
            for_pieces(vp, [&](const Piece& p) {
                copy_column(m.coarse_volume[k], base_volume, lit.coarse_volume[k], p);
            });
            const std::vector<std::int32_t> up = copy_map(d.coarse_volume[k], base_volume.size());
            const std::vector<Piece> pp =
                pieces_of(d.parent[k], base_parent.size(), lit.parent[k].size(), level.c_str());
            m.parent[k].resize(total_rows(pp));
            for_pieces(pp, [&](const Piece& p) {
                copy_column(m.parent[k], base_parent, lit.parent[k], p);
                if (p.base_first >= 0)
                    for (std::size_t s = p.step_first; s < p.step_first + p.count; ++s)
                        m.parent[k][s] = image(up, m.parent[k][s]);
            });
        }
    }

    // Wetted surface.
    {
        const Surface<Dim>& bs = base.wetted_surface;
        const Surface<Dim>& ls = lit.wetted_surface;
        Surface<Dim>& ms = m.wetted_surface;
        const std::vector<Piece> vp =
            pieces_of(d.vertices, bs.vertices.size(), ls.vertices.size(), "surface vertex");
        ms.vertices.resize(total_rows(vp));
        for_pieces(vp,
                   [&](const Piece& p) { copy_column(ms.vertices, bs.vertices, ls.vertices, p); });
        const std::vector<std::int32_t> v_map = copy_map(d.vertices, bs.vertices.size());
        check_literal_size(ls.facet_component, ls.facets.size(), "surface facet");
        const std::vector<Piece> fp =
            pieces_of(d.facets, bs.facets.size(), ls.facets.size(), "surface facet");
        ms.facets.resize(total_rows(fp));
        ms.facet_component.resize(total_rows(fp));
        for_pieces(fp, [&](const Piece& p) {
            copy_column(ms.facets, bs.facets, ls.facets, p);
            copy_column(ms.facet_component, bs.facet_component, ls.facet_component, p);
            if (p.base_first >= 0)
                for (std::size_t s = p.step_first; s < p.step_first + p.count; ++s)
                    for (auto& v : ms.facets[s]) v = image(v_map, v);
        });
    }
    return m;
}

template <int Dim>
std::uint64_t write_mesh_difference(const fs::path& path, const MeshDifference<Dim>& d,
                                    const fs::path& base_path, std::uint64_t base_content_id) {
    const fs::path folder = fs::absolute(path).parent_path().lexically_normal();
    const fs::path base = fs::absolute(base_path).lexically_normal();
    fs::path relative = base.lexically_relative(folder);
    if (relative.empty()) relative = base;

    ContainerWriter w(ContainerKind::mesh_difference, Dim);
    // The literal rows: the sections of a mesh file, each packed (see pack) as "z.<name>".
    ContentIdBuilder literal;
    const MeshSections<Dim> sections(d.literal);
    sections.add_to(literal);
    for (const auto& [key, value] : literal.metadata()) w.set_metadata(key, value);
    // The runs, packed alike.
    literal.add_array("runs.cell", d.cells);
    literal.add_array("runs.face", d.faces);
    literal.add_array("runs.wall", d.walls);
    literal.add_array("runs.surface.vertex", d.vertices);
    literal.add_array("runs.surface.facet", d.facets);
    if (d.parent.size() != d.coarse_volume.size())
        throw std::invalid_argument("write_mesh_difference: multigrid runs disagree");
    for (std::size_t k = 0; k < d.parent.size(); ++k) {
        literal.add_array(fmt::format("runs.mg.{}.parent", k + 1), d.parent[k]);
        literal.add_array(fmt::format("runs.mg.{}.volume", k + 1), d.coarse_volume[k]);
    }
    std::vector<std::vector<std::byte>> packed(literal.sections().size());
    tbb::parallel_for(std::size_t{0}, packed.size(), [&](std::size_t i) {
        packed[i] = pack(literal.sections()[i].data, literal.sections()[i].element_size);
    });
    for (std::size_t i = 0; i < packed.size(); ++i)
        w.add_bytes("z." + literal.sections()[i].name, packed[i]);
    w.set_metadata("encoding", literal_encoding);
    w.set_metadata("base", relative.generic_string());
    w.set_metadata("base_id", hex_id(base_content_id));
    w.set_metadata("step_id", hex_id(d.step_content_id));
    std::vector<std::uint64_t> shape{d.base.cells, d.base.faces, d.base.walls, d.base.vertices,
                                     d.base.facets};
    shape.insert(shape.end(), d.base.coarse_cells.begin(), d.base.coarse_cells.end());
    w.add_array("base.shape", shape);
    w.write(path);
    return d.step_content_id;
}

template <int Dim> MeshDifference<Dim>
read_mesh_difference(const fs::path& path, fs::path& base_path, std::uint64_t& base_content_id) {
    const ContainerReader r(path, ContainerKind::mesh_difference, Dim);
    if (r.metadata("encoding") != literal_encoding)
        throw InputError(fmt::format("{}: a mesh difference of another encoding ('{}', this "
                                     "cartwheel reads '{}'): rebuild it",
                                     path.string(), r.metadata("encoding"), literal_encoding));
    MeshDifference<Dim> d;
    {
        std::vector<std::string> names;
        std::vector<std::vector<std::byte>> packed;
        for (const std::string& name : r.section_names())
            if (name.starts_with("z.")) {
                names.push_back(name.substr(2));
                packed.push_back(r.bytes(name));
            }
        std::vector<std::vector<std::byte>> raw(packed.size());
        tbb::parallel_for(std::size_t{0}, packed.size(), [&](std::size_t i) {
            raw[i] = unpack(packed[i], fmt::format("{}: section 'z.{}'", path.string(), names[i]));
        });
        SectionMap literal(path);
        for (const char* key : {"case", "step", "time_s"})
            literal.set_metadata(key, r.metadata(key));
        for (std::size_t i = 0; i < names.size(); ++i) literal.add(names[i], std::move(raw[i]));
        d.literal = read_mesh_sections<Dim>(literal);
        d.cells = literal.array<CopyRun>("runs.cell");
        d.faces = literal.array<CopyRun>("runs.face");
        d.walls = literal.array<CopyRun>("runs.wall");
        d.vertices = literal.array<CopyRun>("runs.surface.vertex");
        d.facets = literal.array<CopyRun>("runs.surface.facet");
        for (std::size_t k = 1; literal.has(fmt::format("runs.mg.{}.parent", k)); ++k) {
            d.parent.push_back(literal.array<CopyRun>(fmt::format("runs.mg.{}.parent", k)));
            d.coarse_volume.push_back(literal.array<CopyRun>(fmt::format("runs.mg.{}.volume", k)));
        }
    }
    const std::string base = r.metadata("base");
    if (base.empty())
        throw InputError(fmt::format("{}: names no base mesh ('base' metadata)", path.string()));
    base_path = fs::path(base).is_absolute() ? fs::path(base) : path.parent_path() / base;
    base_content_id = parse_hex_id(r, "base_id");
    d.step_content_id = parse_hex_id(r, "step_id");
    const auto shape = r.array<std::uint64_t>("base.shape");
    if (shape.size() < 5)
        throw InputError(fmt::format("{}: invalid 'base.shape' section", path.string()));
    d.base = {shape[0], shape[1], shape[2],
              shape[3], shape[4], std::vector<std::uint64_t>(shape.begin() + 5, shape.end())};
    if (d.parent.size() != d.literal.parent.size())
        throw InputError(fmt::format("{}: {} multigrid levels of runs but {} of rows",
                                     path.string(), d.parent.size(), d.literal.parent.size()));
    return d;
}

template <int Dim> StepMesh<Dim> StepMeshReader<Dim>::read(const fs::path& path) {
    if (peek_kind(path) != ContainerKind::mesh_difference) {
        const ContainerReader r(path, ContainerKind::mesh, Dim);
        StepMesh<Dim> out{read_mesh_sections<Dim>(r), r.content_id()};
        if (const std::string problem = check_mesh(out.mesh); !problem.empty())
            throw InputError(fmt::format("{}: inconsistent mesh: {}", path.string(), problem));
        return out;
    }
    fs::path base_path;
    std::uint64_t base_id = 0;
    const MeshDifference<Dim> d = read_mesh_difference<Dim>(path, base_path, base_id);
    std::error_code ec;
    if (!fs::exists(base_path, ec))
        throw InputError(
            fmt::format("{}: its base mesh {} is missing", path.string(), base_path.string()));
    try {
        const ContainerReader br(base_path, ContainerKind::mesh, Dim);
        if (br.content_id() != base_id)
            throw InputError(fmt::format(
                "{}: its base mesh {} has changed (content id {}, the difference was made "
                "against {}): rebuild the step",
                path.string(), base_path.string(), hex_id(br.content_id()), hex_id(base_id)));
        const fs::path canonical = fs::weakly_canonical(base_path);
        if (!m_base || m_base_path != canonical || m_base_id != base_id) {
            m_base.reset();
            m_base = std::make_unique<CartesianMesh<Dim>>(read_mesh_sections<Dim>(br));
            m_base_path = canonical;
            m_base_id = base_id;
        }
    } catch (const InputError& e) {
        if (std::string(e.what()).starts_with(path.string() + ":")) throw;
        throw InputError(fmt::format("{}: base mesh: {}", path.string(), e.what()));
    }
    StepMesh<Dim> out;
    try {
        out.mesh = apply_difference(*m_base, d);
    } catch (const std::invalid_argument& e) {
        throw InputError(fmt::format("{}: does not apply to its base mesh {}: {}", path.string(),
                                     base_path.string(), e.what()));
    }
    if (const std::string problem = check_mesh(out.mesh); !problem.empty())
        throw InputError(
            fmt::format("{}: the assembled step mesh is inconsistent: {}", path.string(), problem));
    out.content_id = mesh_content_id(out.mesh);
    if (out.content_id != d.step_content_id)
        throw InputError(fmt::format("{}: the assembled step mesh has content id {}, the file "
                                     "expects {} (corrupt difference)",
                                     path.string(), hex_id(out.content_id),
                                     hex_id(d.step_content_id)));
    return out;
}

template <int Dim> StepMesh<Dim> read_step_mesh(const fs::path& path) {
    return StepMeshReader<Dim>().read(path);
}

bool is_mesh_difference(const fs::path& path) {
    return peek_kind(path) == ContainerKind::mesh_difference;
}

int step_mesh_dimension(const fs::path& path) {
    return ContainerReader(path, peek_kind(path)).dimension();
}

std::uint64_t read_step_mesh_content_id(const fs::path& path) {
    const ContainerKind kind = peek_kind(path);
    const ContainerReader r(path, kind);
    return kind == ContainerKind::mesh ? r.content_id() : parse_hex_id(r, "step_id");
}

template MeshShape mesh_shape(const CartesianMesh<2>&);
template MeshShape mesh_shape(const CartesianMesh<3>&);
template struct MeshDifference<2>;
template struct MeshDifference<3>;
template MeshDifference<2> make_difference(const CartesianMesh<2>&, const CartesianMesh<2>&);
template MeshDifference<3> make_difference(const CartesianMesh<3>&, const CartesianMesh<3>&);
template CartesianMesh<2> apply_difference(const CartesianMesh<2>&, const MeshDifference<2>&);
template CartesianMesh<3> apply_difference(const CartesianMesh<3>&, const MeshDifference<3>&);
template std::uint64_t write_mesh_difference(const fs::path&, const MeshDifference<2>&,
                                             const fs::path&, std::uint64_t);
template std::uint64_t write_mesh_difference(const fs::path&, const MeshDifference<3>&,
                                             const fs::path&, std::uint64_t);
template MeshDifference<2> read_mesh_difference(const fs::path&, fs::path&, std::uint64_t&);
template MeshDifference<3> read_mesh_difference(const fs::path&, fs::path&, std::uint64_t&);
template class StepMeshReader<2>;
template class StepMeshReader<3>;
template StepMesh<2> read_step_mesh(const fs::path&);
template StepMesh<3> read_step_mesh(const fs::path&);

} // namespace cartwheel
