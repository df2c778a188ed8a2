// InsideTest3: ray parity with Embree 3 (see inside.hpp for the method and its tolerance).
//
// Embree traces in single precision; every crossing it reports is recomputed here in double
// precision against the double triangle, which tells how close to an edge or to the point
// the crossing is. Embree is watertight in its own float geometry (RTC_SCENE_FLAG_ROBUST),
// so a crossing it misses or doubles can only be within the float tolerance of an edge of a
// reported triangle: such rays are rejected and replaced.
#include "mesher/surface/inside.hpp"

#include "common/core/error.hpp"
#include "mesher/surface/fp_environment.hpp"
#include "mesher/surface/shells.hpp"

#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <string>

#include <embree3/rtcore.h>
#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace cartwheel {

namespace {

using surface_detail::Denormals;
using surface_detail::ScopedLibraryFpEnv;

constexpr int direction_count = 15;

/// Fixed ray directions: a spherical Fibonacci sequence with irrational offsets, keeping only
/// directions whose every component is at least 0.15 in magnitude, so that no ray runs along
/// or nearly along an axis plane (which would graze every axis-aligned wall, such as a flat
/// base) and, the golden-angle turns being irrational, none along a lattice diagonal.
std::array<Vec3, direction_count> ray_directions() {
    std::array<Vec3, direction_count> dirs;
    const double golden_angle = 2.399963229728653; // pi (3 - sqrt 5)
    const double offset = 0.6180339887498949;      // (sqrt 5 - 1) / 2
    const int candidates = 40;
    std::size_t found = 0;
    for (int k = 0; k < candidates && found < dirs.size(); ++k) {
        const double z = 1.0 - 2.0 * (k + 0.5 + 0.1 * offset) / (candidates + 0.2);
        const double r = std::sqrt(1.0 - z * z);
        const double phi = golden_angle * k + offset;
        const Vec3 d(r * std::cos(phi), r * std::sin(phi), z);
        if (d.cwiseAbs().minCoeff() >= 0.15) dirs[found++] = d;
    }
    if (found < dirs.size()) throw std::logic_error("inside test: too few ray directions");
    return dirs;
}

/// First Embree error raised on a device, turned into an exception after the call.
struct ErrorState {
    std::mutex mutex;
    RTCError code = RTC_ERROR_NONE;
    std::string message;
};

void record_error(void* user, RTCError code, const char* text) {
    auto* state = static_cast<ErrorState*>(user);
    const std::lock_guard<std::mutex> lock(state->mutex);
    if (state->code != RTC_ERROR_NONE) return;
    state->code = code;
    state->message = text != nullptr ? text : "";
}

/// One crossing reported by Embree.
struct Hit {
    unsigned geom = 0;
    unsigned prim = 0;
    bool operator<(const Hit& o) const { return geom != o.geom ? geom < o.geom : prim < o.prim; }
    bool operator==(const Hit& o) const { return geom == o.geom && prim == o.prim; }
};

/// Embree's context, extended with where the filter puts the hits (Embree passes the context
/// pointer through unchanged to the filter; the standard way to give a filter state).
struct HitContext {
    RTCIntersectContext context; // must stay the first member
    std::vector<Hit>* hits = nullptr;
};

/// Records every hit and rejects it, so traversal continues to the end of the ray.
void collect_hit(const RTCFilterFunctionNArguments* args) {
    const auto* ctx = reinterpret_cast<const HitContext*>(args->context);
    for (unsigned i = 0; i < args->N; ++i) {
        if (args->valid[i] != -1) continue;
        ctx->hits->push_back(
            {RTCHitN_geomID(args->hit, args->N, i), RTCHitN_primID(args->hit, args->N, i)});
        args->valid[i] = 0;
    }
}

} // namespace

struct InsideTest3::Impl {
    struct DeviceHandle {
        RTCDevice device = nullptr;
        ~DeviceHandle() {
            if (device != nullptr) rtcReleaseDevice(device);
        }
    };
    struct SceneHandle {
        RTCScene scene = nullptr;
        ~SceneHandle() {
            if (scene != nullptr) rtcReleaseScene(scene);
        }
    };

    // Declaration order is destruction order in reverse: scene, then device, then the error
    // state the device reports into.
    std::unique_ptr<ErrorState> errors = std::make_unique<ErrorState>();
    DeviceHandle device;
    SceneHandle scene;
    InsideOptions options;
    Vec3 centre = Vec3::Zero();                        ///< subtracted from every coordinate
    Vec3 box_lo = Vec3::Zero(), box_hi = Vec3::Zero(); ///< local frame
    double extent = 0.0;                               ///< largest |local coordinate| of a vertex
    std::vector<Vec3> vertices;                        ///< local frame, double
    std::vector<std::vector<std::array<std::int32_t, 3>>> shell_triangles;
    std::array<Vec3, direction_count> directions = ray_directions();

    void check(const char* call) const {
        const std::lock_guard<std::mutex> lock(errors->mutex);
        if (errors->code != RTC_ERROR_NONE)
            throw std::runtime_error(fmt::format("Embree error {} in {}: {}",
                                                 static_cast<int>(errors->code), call,
                                                 errors->message));
    }

    /// The vote of one ray from `origin` along the unit vector `dir` (local frame): +1 inside,
    /// 0 outside, -1 rejected (see inside.hpp). `tolerance` is the float tolerance (length).
    int cast(const Vec3& origin, const Vec3& dir, double tolerance, std::vector<Hit>& hits) const;
    InsideVote vote(const Vec3& point, std::vector<Hit>& hits) const;
};

int InsideTest3::Impl::cast(const Vec3& origin, const Vec3& dir, double tolerance,
                            std::vector<Hit>& hits) const {
    hits.clear();
    HitContext ctx;
    rtcInitIntersectContext(&ctx.context);
    ctx.hits = &hits;
    RTCRayHit rh{};
    rh.ray.org_x = static_cast<float>(origin.x());
    rh.ray.org_y = static_cast<float>(origin.y());
    rh.ray.org_z = static_cast<float>(origin.z());
    rh.ray.dir_x = static_cast<float>(dir.x());
    rh.ray.dir_y = static_cast<float>(dir.y());
    rh.ray.dir_z = static_cast<float>(dir.z());
    rh.ray.tnear = 0.0f;
    rh.ray.tfar = std::numeric_limits<float>::infinity();
    rh.ray.mask = 0xFFFFFFFFU;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(scene.scene, &ctx.context, &rh);
    // Spatial splits may report one triangle twice.
    std::sort(hits.begin(), hits.end());
    hits.erase(std::unique(hits.begin(), hits.end()), hits.end());

    bool inside = false;
    std::size_t i = 0;
    while (i < hits.size()) {
        const unsigned geom = hits[i].geom;
        int net = 0; // exits minus entries of this shell
        for (; i < hits.size() && hits[i].geom == geom; ++i) {
            const auto& t = shell_triangles[geom][hits[i].prim];
            const Vec3& a = vertices[static_cast<std::size_t>(t[0])];
            const Vec3& b = vertices[static_cast<std::size_t>(t[1])];
            const Vec3& c = vertices[static_cast<std::size_t>(t[2])];
            const Vec3 n = (b - a).cross(c - a);
            const double n_norm = n.norm();
            const double cosine = dir.dot(n) / n_norm;
            const double plane_distance = (a - origin).dot(n) / n_norm; // along +n
            if (std::abs(plane_distance) <= tolerance) return -1;       // point on the surface
            if (std::abs(cosine) < 1e-12) return -1;                    // ray in the plane
            const double t_hit = plane_distance / cosine;
            if (t_hit <= 0.0) return -1;
            const Vec3 x = origin + t_hit * dir;
            // Signed in-plane distance to each edge line (positive inside the triangle): the
            // float crossing may be off by tolerance / |cos| in the plane.
            const double margin = tolerance / std::abs(cosine);
            const std::array<const Vec3*, 3> corner{&a, &b, &c};
            for (int e = 0; e < 3; ++e) {
                const Vec3& p = *corner[static_cast<std::size_t>(e)];
                const Vec3& q = *corner[static_cast<std::size_t>((e + 1) % 3)];
                const double d = (q - p).cross(x - p).dot(n) / ((q - p).norm() * n_norm);
                if (d <= margin) return -1;
            }
            net += cosine > 0.0 ? 1 : -1;
        }
        if (net != 0 && net != 1) return -1; // a crossing missed or doubled
        inside = inside || net == 1;
    }
    return inside ? 1 : 0;
}

InsideVote InsideTest3::Impl::vote(const Vec3& point, std::vector<Hit>& hits) const {
    const Vec3 origin = point - centre;
    // Float rounding of the vertices and of the ray origin, with room for Embree's own
    // arithmetic: 64 float ulps of the largest coordinate involved.
    const double tolerance = 64.0 * FLT_EPSILON * std::max(extent, origin.cwiseAbs().maxCoeff());
    InsideVote v;
    const auto wanted = static_cast<std::uint8_t>(options.rays);
    bool outside_box = false;
    for (int d = 0; d < 3; ++d)
        outside_box =
            outside_box || origin[d] < box_lo[d] - tolerance || origin[d] > box_hi[d] + tolerance;
    if (outside_box) {
        v.rays_outside = wanted;
        v.certain = true;
        return v;
    }
    for (int k = 0; k < options.max_rays && v.rays_inside + v.rays_outside < wanted; ++k) {
        const int r = cast(origin, directions[static_cast<std::size_t>(k)], tolerance, hits);
        if (r < 0)
            ++v.rays_rejected;
        else if (r == 1)
            ++v.rays_inside;
        else
            ++v.rays_outside;
    }
    v.inside = v.rays_inside > v.rays_outside;
    v.certain =
        v.rays_inside + v.rays_outside == wanted && (v.rays_inside == 0 || v.rays_outside == 0);
    return v;
}

InsideTest3::InsideTest3(const Triangulation& surface, InsideOptions options)
    : m_impl(std::make_unique<Impl>()) {
    Impl& m = *m_impl;
    if (options.rays < 1 || options.rays > direction_count || options.max_rays < options.rays ||
        options.max_rays > direction_count)
        throw InputError(fmt::format("inside test: rays = {} and max_rays = {} must satisfy "
                                     "1 <= rays <= max_rays <= {}",
                                     options.rays, options.max_rays, direction_count));
    if (surface.facets.empty()) throw InputError("inside test: the surface has no triangles");
    m.options = options;
    const Bounds<3> box = bounds(surface);
    m.centre = 0.5 * (box.lo + box.hi);
    m.box_lo = box.lo - m.centre;
    m.box_hi = box.hi - m.centre;
    m.extent = std::max(m.box_lo.cwiseAbs().maxCoeff(), m.box_hi.cwiseAbs().maxCoeff());
    m.vertices.reserve(surface.vertices.size());
    for (const Vec3& p : surface.vertices) m.vertices.push_back(p - m.centre);

    const ShellSet<3> shells = find_shells(surface);
    ScopedLibraryFpEnv fp(Denormals::flush_to_zero);
    m.device.device = rtcNewDevice(nullptr);
    if (m.device.device == nullptr)
        throw std::runtime_error(fmt::format("Embree: rtcNewDevice failed (error {})",
                                             static_cast<int>(rtcGetDeviceError(nullptr))));
    rtcSetDeviceErrorFunction(m.device.device, record_error, m.errors.get());
    m.scene.scene = rtcNewScene(m.device.device);
    m.check("rtcNewScene");
    rtcSetSceneFlags(m.scene.scene, RTC_SCENE_FLAG_ROBUST);
    for (std::size_t sh = 0; sh < shells.size(); ++sh) {
        const auto& facets = shells.shell_facets[sh];
        auto& triangles = m.shell_triangles.emplace_back();
        triangles.reserve(facets.size());
        RTCGeometry geom = rtcNewGeometry(m.device.device, RTC_GEOMETRY_TYPE_TRIANGLE);
        m.check("rtcNewGeometry");
        // Per-shell vertex arrays (only the vertices the shell uses), in float.
        std::vector<std::int32_t> local(surface.vertices.size(), -1);
        std::vector<std::int32_t> used;
        for (std::int32_t f : facets)
            for (std::int32_t v : surface.facets[f])
                if (local[v] < 0) {
                    local[v] = static_cast<std::int32_t>(used.size());
                    used.push_back(v);
                }
        auto* vb = static_cast<float*>(rtcSetNewGeometryBuffer(
            geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), used.size()));
        auto* ib = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
            geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), facets.size()));
        m.check("rtcSetNewGeometryBuffer");
        for (std::size_t i = 0; i < used.size(); ++i)
            for (int d = 0; d < 3; ++d)
                vb[3 * i + static_cast<std::size_t>(d)] =
                    static_cast<float>(m.vertices[static_cast<std::size_t>(used[i])][d]);
        for (std::size_t i = 0; i < facets.size(); ++i) {
            const auto& t = surface.facets[static_cast<std::size_t>(facets[i])];
            for (int k = 0; k < 3; ++k)
                ib[3 * i + static_cast<std::size_t>(k)] =
                    static_cast<unsigned>(local[t[static_cast<std::size_t>(k)]]);
            triangles.push_back({t[0], t[1], t[2]});
        }
        rtcSetGeometryIntersectFilterFunction(geom, collect_hit);
        rtcCommitGeometry(geom);
        const unsigned id = rtcAttachGeometry(m.scene.scene, geom);
        rtcReleaseGeometry(geom);
        m.check("rtcAttachGeometry");
        if (id != sh) throw std::logic_error("inside test: Embree geometry ids are not 0, 1, ...");
    }
    rtcCommitScene(m.scene.scene);
    m.check("rtcCommitScene");
}

InsideTest3::~InsideTest3() = default;
InsideTest3::InsideTest3(InsideTest3&&) noexcept = default;
InsideTest3& InsideTest3::operator=(InsideTest3&&) noexcept = default;

InsideVote InsideTest3::classify(const Vec3& point) const {
    ScopedLibraryFpEnv fp(Denormals::flush_to_zero);
    std::vector<Hit> hits;
    return m_impl->vote(point, hits);
}

bool InsideTest3::inside(const Vec3& point) const { return classify(point).inside; }

std::vector<InsideVote> InsideTest3::classify(std::span<const Vec3> points) const {
    std::vector<InsideVote> votes(points.size());
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, points.size(), 256),
                      [&](const tbb::blocked_range<std::size_t>& range) {
                          // Per task: the FP environment is per thread.
                          ScopedLibraryFpEnv fp(Denormals::flush_to_zero);
                          std::vector<Hit> hits;
                          hits.reserve(64);
                          for (std::size_t i = range.begin(); i != range.end(); ++i)
                              votes[i] = m_impl->vote(points[i], hits);
                      });
    return votes;
}

std::size_t InsideTest3::shell_count() const { return m_impl->shell_triangles.size(); }

} // namespace cartwheel
