#include "common/geometry/surface_cleanup.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <numeric>

namespace cartwheel {

namespace {

constexpr std::uint64_t sign_bit = std::uint64_t{1} << 63;
constexpr std::uint64_t exponent_bits = 0x7ff0000000000000ULL;
constexpr std::uint64_t mantissa_bits = 0x000fffffffffffffULL;

// Integer-only handling of the bit patterns: no floating-point comparison is made, so a
// (signalling) NaN read from a file cannot raise an exception here.
std::uint64_t coordinate_key(double x) {
    std::uint64_t bits = std::bit_cast<std::uint64_t>(x);
    if (bits == sign_bit) bits = 0; // -0.0 == +0.0
    return bits;
}

bool is_nan_bits(std::uint64_t bits) {
    return (bits & exponent_bits) == exponent_bits && (bits & mantissa_bits) != 0;
}

} // namespace

template <int Dim> std::size_t merge_duplicate_vertices(Surface<Dim>& surface) {
    const std::size_t n = surface.vertices.size();
    std::vector<std::array<std::uint64_t, Dim>> keys(n);
    std::vector<bool> has_nan(n, false);
    for (std::size_t i = 0; i < n; ++i)
        for (int d = 0; d < Dim; ++d) {
            keys[i][d] = coordinate_key(surface.vertices[i][d]);
            if (is_nan_bits(keys[i][d])) has_nan[i] = true;
        }
    std::vector<std::int32_t> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](std::int32_t a, std::int32_t b) {
        return keys[a] != keys[b] ? keys[a] < keys[b] : a < b;
    });
    // representative[i]: the first vertex with the same coordinates as i.
    std::vector<std::int32_t> representative(n);
    for (std::size_t k = 0; k < n; ++k) {
        const std::int32_t i = order[k];
        if (k > 0 && !has_nan[i] && keys[order[k - 1]] == keys[i])
            representative[i] = representative[order[k - 1]];
        else
            representative[i] = i;
    }
    std::vector<std::int32_t> new_index(n, -1);
    std::vector<typename Surface<Dim>::Point> kept;
    kept.reserve(n);
    for (std::size_t i = 0; i < n; ++i)
        if (representative[i] == static_cast<std::int32_t>(i)) {
            new_index[i] = static_cast<std::int32_t>(kept.size());
            kept.push_back(surface.vertices[i]);
        }
    const std::size_t removed = n - kept.size();
    if (removed == 0) return 0;
    for (auto& f : surface.facets)
        for (auto& v : f) v = new_index[representative[v]];
    surface.vertices = std::move(kept);
    return removed;
}

template <int Dim> std::size_t drop_duplicate_facets(Surface<Dim>& surface) {
    using Key = std::array<std::int32_t, Dim + 1>;
    const std::size_t n = surface.facets.size();
    std::vector<Key> keys(n);
    for (std::size_t i = 0; i < n; ++i) {
        auto f = surface.facets[i];
        // Same oriented triangle whatever vertex it starts from: rotate the smallest first.
        // (A segment has no rotation that keeps its direction.)
        if constexpr (Dim == 3)
            std::rotate(f.begin(), std::min_element(f.begin(), f.end()), f.end());
        for (int d = 0; d < Dim; ++d) keys[i][d] = f[d];
        keys[i][Dim] = surface.facet_component[i];
    }
    std::vector<std::int32_t> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](std::int32_t a, std::int32_t b) {
        return keys[a] != keys[b] ? keys[a] < keys[b] : a < b;
    });
    std::vector<bool> drop(n, false);
    for (std::size_t k = 1; k < n; ++k)
        if (keys[order[k]] == keys[order[k - 1]]) drop[order[k]] = true;
    std::size_t kept = 0;
    for (std::size_t i = 0; i < n; ++i)
        if (!drop[i]) {
            surface.facets[kept] = surface.facets[i];
            surface.facet_component[kept] = surface.facet_component[i];
            ++kept;
        }
    surface.facets.resize(kept);
    surface.facet_component.resize(kept);
    return n - kept;
}

template std::size_t merge_duplicate_vertices(Surface<2>&);
template std::size_t merge_duplicate_vertices(Surface<3>&);
template std::size_t drop_duplicate_facets(Surface<2>&);
template std::size_t drop_duplicate_facets(Surface<3>&);

} // namespace cartwheel
