// Sutherland-Hodgman clipping of a triangle by the 6 perturbed box planes, on labelled
// vertices (detail/clip.hpp): the side of every vertex is an exact predicate on input doubles,
// the new points are computed canonically from what they are, never from the clipped polygon.
#include "mesher/cutcell/detail/clip.hpp"

#include <stdexcept>
#include <string>
#include <utility>

namespace cartwheel::cutcell_detail {
namespace {

struct Clipper {
    const Bounds<3>& box;
    const Surface<3>& surface;
    ClippedFacet<3>& poly;

    /// Exact: is labelled vertex i of the polygon inside plane p?
    bool inside(int i, int p) const {
        const Label& l = poly.labels[i];
        const int a = plane_axis(p);
        const bool lower = plane_side(p) == 0;
        switch (l.kind) {
        case LabelKind::vertex:
            return vertex_inside(box, poly.points[i], p);
        case LabelKind::edge: {
            const int q = l.plane0;
            if (plane_axis(q) == a) return true; // on the opposite face of the same axis
            const int s =
                edge_point_side(surface.vertices[l.v0].data(), surface.vertices[l.v1].data(),
                                plane_axis(q), plane_value(box, q), a, plane_value(box, p));
            return lower ? s > 0 : s < 0;
        }
        case LabelKind::facet: {
            if (plane_axis(l.plane0) == a || plane_axis(l.plane1) == a) return true;
            Vec3 c;
            c[plane_axis(l.plane0)] = plane_value(box, l.plane0);
            c[plane_axis(l.plane1)] = plane_value(box, l.plane1);
            c[a] = plane_value(box, p);
            const int s = crossing_side<3>(poly.corners, c, a);
            return lower ? s > 0 : s < 0;
        }
        }
        return false;
    }

    /// The vertex where the edge of support `sup` crosses plane p.
    void cross(const Support& sup, int p, Label& label, Vec3& x) const {
        if (!sup.on_plane) {
            label = Label{LabelKind::edge, static_cast<std::uint8_t>(p), 0, sup.v0, sup.v1};
            x = edge_point<3>(surface.vertices[sup.v0], surface.vertices[sup.v1], plane_axis(p),
                              plane_value(box, p), box);
            return;
        }
        const int q0 = std::min<int>(sup.plane, p), q1 = std::max<int>(sup.plane, p);
        label = Label{LabelKind::facet, static_cast<std::uint8_t>(q0),
                      static_cast<std::uint8_t>(q1), -1, -1};
        const int a0 = plane_axis(q0), a1 = plane_axis(q1), k = 3 - a0 - a1;
        const double c0 = plane_value(box, q0), c1 = plane_value(box, q1);
        // Plane equation from the facet's own vertices, in their stored order: every cell
        // that meets this (facet, line) pair computes the same bits.
        const FacetPoints<3>& f = poly.corners;
        const Vec3 n = (f[1] - f[0]).cross(f[2] - f[0]);
        double xk = f[0][k];
        if (n[k] != 0.0) xk -= (n[a0] * (c0 - f[0][a0]) + n[a1] * (c1 - f[0][a1])) / n[k];
        x[a0] = c0;
        x[a1] = c1;
        x[k] = std::clamp(xk, box.lo[k], box.hi[k]);
    }

    void clip(int p) {
        std::array<Label, max_clip_vertices> labels;
        std::array<Vec3, max_clip_vertices> points;
        std::array<Support, max_clip_vertices> supports;
        std::array<bool, max_clip_vertices> in;
        for (int i = 0; i < poly.count; ++i) in[i] = inside(i, p);
        int m = 0;
        for (int i = 0; i < poly.count; ++i) {
            const int j = (i + 1) % poly.count;
            if (in[i]) {
                labels[m] = poly.labels[i];
                points[m] = poly.points[i];
                supports[m++] = poly.supports[i];
            }
            if (in[i] != in[j]) {
                cross(poly.supports[i], p, labels[m], points[m]);
                // Leaving: the next edge runs along the plane to the entry point.
                supports[m++] =
                    in[i] ? Support{true, static_cast<std::uint8_t>(p), -1, -1} : poly.supports[i];
            }
        }
        poly.count = m;
        poly.labels = labels;
        poly.points = points;
        poly.supports = supports;
    }
};

} // namespace

template <> bool clip_facet<3>(const Bounds<3>& box, const Surface<3>& surface, std::int32_t facet,
                               ClippedFacet<3>& out) {
    const auto& f = surface.facets[facet];
    std::uint32_t outside_mask[3] = {0, 0, 0};
    for (int i = 0; i < 3; ++i)
        for (int p = 0; p < 6; ++p)
            if (!vertex_inside(box, surface.vertices[f[i]], p)) outside_mask[i] |= 1u << p;
    if (outside_mask[0] & outside_mask[1] & outside_mask[2]) return false; // all beyond a plane
    out.facet = facet;
    out.count = 3;
    for (int i = 0; i < 3; ++i) {
        const int j = (i + 1) % 3;
        out.corners[i] = surface.vertices[f[i]];
        out.points[i] = out.corners[i];
        out.labels[i] = Label{LabelKind::vertex, 0, 0, f[i], -1};
        out.supports[i] = Support{false, 0, std::min(f[i], f[j]), std::max(f[i], f[j])};
    }
    const std::uint32_t need = outside_mask[0] | outside_mask[1] | outside_mask[2];
    if (need == 0) return true;
    if (normal_sign<3>(out.corners, 0) == 0 && normal_sign<3>(out.corners, 1) == 0 &&
        normal_sign<3>(out.corners, 2) == 0)
        throw std::invalid_argument("compute_cut_cell: zero-area facet " + std::to_string(facet));
    Clipper clipper{box, surface, out};
    for (int p = 0; p < 6 && out.count > 0; ++p)
        if (need & (1u << p)) clipper.clip(p);
    return out.count >= 3;
}

} // namespace cartwheel::cutcell_detail
