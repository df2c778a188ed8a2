// Refinement requests from a case (see refine.hpp).
#include "mesher/octree/overlap.hpp"
#include "mesher/octree/refine.hpp"

namespace cartwheel {

template <int Dim> RegionRequest<Dim> region_request(const RefineRegion& region) {
    RegionRequest<Dim> r;
    r.level = region.level;
    r.name = region.where.empty() ? "refine region" : region.where;
    r.touches = [region](const Box<Dim>& box) { return region_touches_box<Dim>(region, box); };
    return r;
}

template <int Dim>
RefineRequest<Dim> make_refine_request(const Case& c, const Surface<Dim>& surface) {
    RefineRequest<Dim> request;
    std::vector<int> max_level(surface.components.size());
    request.component_min_level.resize(surface.components.size());
    for (std::size_t i = 0; i < surface.components.size(); ++i) {
        const ComponentSettings& s = c.geometry.settings_for(surface.components[i].name);
        max_level[i] = s.max_level;
        request.component_min_level[i] = s.min_level;
    }
    request.facet_max_level.resize(surface.facet_count());
    for (std::size_t f = 0; f < surface.facet_count(); ++f)
        request.facet_max_level[f] =
            max_level[static_cast<std::size_t>(surface.facet_component[f])];
    for (const RefineRegion& region : c.refine)
        request.regions.push_back(region_request<Dim>(region));
    request.base_level = c.domain.base_level;
    request.feature_levels = c.geometry.feature_levels;
    request.feature_angle_deg = c.geometry.feature_angle_deg;
    request.buffer_layers = c.geometry.buffer_layers;
    return request;
}

template RegionRequest<2> region_request<2>(const RefineRegion&);
template RegionRequest<3> region_request<3>(const RefineRegion&);
template RefineRequest<2> make_refine_request<2>(const Case&, const Surface<2>&);
template RefineRequest<3> make_refine_request<3>(const Case&, const Surface<3>&);

} // namespace cartwheel
