#include "common/shapes/airfoils.hpp"

#include "common/shapes/mesh_builder.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace cartwheel {

namespace {

constexpr double a1 = 0.2969, a2 = -0.1260, a3 = -0.3516, a4 = 0.2843;
constexpr double a5_standard = -0.1015, a5_closed = -0.1036;

/// The 4-digit polynomial y / (5 t) and its derivative.
double naca_polynomial(double x, double a5) {
    return a1 * std::sqrt(x) + x * (a2 + x * (a3 + x * (a4 + x * a5)));
}
double naca_polynomial_slope(double x, double a5) {
    return 0.5 * a1 / std::sqrt(x) + a2 + x * (2.0 * a3 + x * (3.0 * a4 + x * 4.0 * a5));
}

/// One closed loop through `points` in order.
Polyline loop(const std::vector<Vec2>& points, const std::string& name) {
    Polyline p;
    p.vertices = points;
    const auto n = static_cast<std::int32_t>(points.size());
    for (std::int32_t i = 0; i < n; ++i) p.facets.push_back({i, (i + 1) % n});
    p.facet_component.assign(points.size(), 0);
    p.components.push_back(Component{1, name});
    return p;
}

/// Points from a (included) to b (excluded) in `pieces` equal steps.
void add_edge(std::vector<Vec2>& out, const Vec2& a, const Vec2& b, int pieces) {
    for (int k = 0; k < pieces; ++k) {
        const double f = static_cast<double>(k) / pieces;
        out.push_back((1.0 - f) * a + f * b);
    }
}

} // namespace

double naca4_extended_chord() {
    // Newton from x = 1 (the polynomial is 0.0021 there, its slope -0.234): converges in a
    // handful of steps; computed once.
    static const double x_end = [] {
        double x = 1.0;
        for (int i = 0; i < 50; ++i) {
            const double step =
                naca_polynomial(x, a5_standard) / naca_polynomial_slope(x, a5_standard);
            x -= step;
            if (std::abs(step) < 1e-15) break;
        }
        return x;
    }();
    return x_end;
}

double naca4_half_thickness(double thickness, NacaClosure closure, double x) {
    if (closure == NacaClosure::modified) return 5.0 * thickness * naca_polynomial(x, a5_closed);
    const double x_end = naca4_extended_chord();
    return 5.0 * thickness * naca_polynomial(x * x_end, a5_standard) / x_end;
}

std::string set_naca4_digits(Naca4Spec& spec, const std::string& digits) {
    if (digits.size() != 4) return "must be four digits, for example \"0012\"";
    for (char c : digits)
        if (c < '0' || c > '9') return "must be four digits, for example \"0012\"";
    const int m = digits[0] - '0';
    const int p = digits[1] - '0';
    const int tt = (digits[2] - '0') * 10 + (digits[3] - '0');
    if (tt == 0) return "thickness digits must not be 00";
    if (m > 0 && p == 0) return "a cambered section needs a camber position digit (1-9)";
    if (m == 0 && p != 0) return "camber position given without camber";
    spec.max_camber = m / 100.0;
    spec.camber_position = p / 10.0;
    spec.thickness = tt / 100.0;
    return {};
}

Polyline make_naca4(const Naca4Spec& spec) {
    const int n = spec.points_per_side - 1; // segments per side
    if (n < 8 || !(spec.chord > 0.0) || !(spec.thickness > 0.0))
        throw std::logic_error("make_naca4: parameters out of range");
    const double m = spec.max_camber;
    const double p = spec.camber_position;
    auto camber = [&](double x, double& slope) {
        slope = 0.0;
        if (m == 0.0) return 0.0;
        if (x < p) {
            slope = 2.0 * m / (p * p) * (p - x);
            return m / (p * p) * (2.0 * p * x - x * x);
        }
        slope = 2.0 * m / ((1.0 - p) * (1.0 - p)) * (p - x);
        return m / ((1.0 - p) * (1.0 - p)) * (1.0 - 2.0 * p + 2.0 * p * x - x * x);
    };
    // Surface point of the unit-chord section at station i (0 = LE, n = TE); the thickness is
    // laid off normal to the mean line (the 4-digit construction).
    auto surface = [&](int i, double side) {
        if (i == 0) return Vec2(0.0, 0.0);
        if (i == n) return Vec2(1.0, 0.0); // closed: exactly the sharp trailing edge
        const double x = 0.5 * (1.0 - std::cos(std::numbers::pi * i / n));
        double slope = 0.0;
        const double yc = camber(x, slope);
        const double yt = naca4_half_thickness(spec.thickness, spec.closure, x);
        const double theta = std::atan(slope);
        return Vec2(x - side * yt * std::sin(theta), yc + side * yt * std::cos(theta));
    };
    std::vector<Vec2> unit;
    unit.reserve(2 * static_cast<std::size_t>(n));
    for (int i = n; i >= 1; --i) unit.push_back(surface(i, 1.0)); // TE, upper toward LE
    for (int i = 0; i < n; ++i) unit.push_back(surface(i, -1.0)); // LE, lower toward TE

    const double a = spec.pitch * std::numbers::pi / 180.0;
    const double ca = std::cos(a);
    const double sa = std::sin(a);
    const Vec2 pivot(spec.pitch_axis, 0.0);
    std::vector<Vec2> points;
    points.reserve(unit.size());
    for (const Vec2& u : unit) {
        // Nose up = clockwise: (dx, dy) -> (dx cos a + dy sin a, -dx sin a + dy cos a).
        const Vec2 d = u - pivot;
        const Vec2 r =
            spec.pitch == 0.0 ? d : Vec2(d.x() * ca + d.y() * sa, -d.x() * sa + d.y() * ca);
        points.push_back(spec.leading_edge + spec.chord * (pivot + r));
    }
    return loop(points, spec.name);
}

Polyline make_wedge(const WedgeSpec& spec) {
    if (!(spec.length > 0.0) || !(spec.half_angle > 0.0) || spec.half_angle > 80.0 ||
        spec.segments < 1)
        throw std::logic_error("make_wedge: parameters out of range");
    const double h = spec.length * std::tan(spec.half_angle * std::numbers::pi / 180.0);
    const Vec2 apex = spec.apex;
    const Vec2 lower = apex + Vec2(spec.length, -h);
    const Vec2 upper = apex + Vec2(spec.length, h);
    const double face = std::hypot(spec.length, h);
    const int base_pieces =
        std::max(1, static_cast<int>(std::lround(spec.segments * 2.0 * h / face)));
    std::vector<Vec2> points;
    add_edge(points, apex, lower, spec.segments);
    add_edge(points, lower, upper, base_pieces);
    add_edge(points, upper, apex, spec.segments);
    return loop(points, spec.name);
}

Polyline make_circle(const CircleSpec& spec) {
    if (!(spec.radius > 0.0) || spec.segments < 3)
        throw std::logic_error("make_circle: parameters out of range");
    std::vector<Vec2> points;
    points.reserve(static_cast<std::size_t>(spec.segments));
    for (int j = 0; j < spec.segments; ++j) {
        points.push_back(spec.centre + spec.radius * shapes_detail::turn_cos_sin(j, spec.segments));
    }
    return loop(points, spec.name);
}

} // namespace cartwheel
