// The few computations the case structs carry.
#include "common/casefile/case.hpp"

#include <algorithm>
#include <cmath>

namespace cartwheel {

namespace {

template <class... F> struct Overloaded : F... { using F::operator()...; };
template <class... F> Overloaded(F...) -> Overloaded<F...>;

} // namespace

std::vector<std::string> GeometryPart::component_names() const {
    return std::visit(Overloaded{[](const FilePart& f) {
                                     std::vector<std::string> names;
                                     for (const auto& kv : f.names) names.push_back(kv.second);
                                     return names;
                                 },
                                 [](const ShapeRecipe& r) { return r.component_names(); }},
                      source);
}

const ComponentSettings& GeometrySettings::settings_for(const std::string& name) const {
    const auto it = components.find(name);
    return it == components.end() ? defaults : it->second;
}

double DomainSettings::root_cell_size() const {
    double h = 0.0;
    for (int i = 0; i < 3; ++i) {
        const int n = root_cells[static_cast<std::size_t>(i)];
        if (hi[i] > lo[i]) h = std::max(h, (hi[i] - lo[i]) / n);
    }
    return h;
}

int DomainSettings::level_for_cell_size(double cell_size) const {
    // Cells at level l measure root / 2^l: the smallest l with root / 2^l <= cell_size. The
    // tolerance keeps an exact power of two (root 4, size 0.5 -> 3) from rounding up.
    const double l = std::log2(root_cell_size() / cell_size);
    return std::max(0, static_cast<int>(std::ceil(l - 1e-9)));
}

bool RefineRegion::contains(const Vec3& x) const {
    if (kind == Kind::box)
        return (x.array() >= lo.array()).all() && (x.array() <= hi.array()).all();
    const Vec3 axis = end - start;
    const double s = (x - start).dot(axis) / axis.squaredNorm();
    if (s < 0.0 || s > 1.0) return false;
    const double r = (x - start - s * axis).norm();
    const double outer = radius_start + s * (radius_end - radius_start);
    return r >= inner_radius && r <= outer;
}

Vec3 Freestream::direction(int dimension) const {
    const double a = deg_to_rad(alpha_deg);
    if (dimension == 2) return Vec3(std::cos(a), std::sin(a), 0.0);
    const double b = deg_to_rad(beta_deg);
    return Vec3(std::cos(a) * std::cos(b), -std::sin(b), std::sin(a) * std::cos(b));
}

bool MotionSettings::time_dependent() const {
    return roll.has_value() || pitching.has_value() ||
           (canards.has_value() && canards->mode != CanardSettings::Mode::fixed);
}

} // namespace cartwheel
