#include "mesher/case_geometry.hpp"

#include <cmath>

#include "common/core/error.hpp"
#include "common/geometry/surface_io.hpp"
#include "common/shapes/transform.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

namespace cartwheel {

double step_time(const Case& c, std::int64_t step) {
    if (c.time.mode == TimeSettings::Mode::steady) {
        if (step != 0)
            throw InputError(fmt::format("{}: step {}: a steady case has step 0 only",
                                         c.info.file.string(), step));
        return 0.0;
    }
    if (step < 0 || step > c.time.steps)
        throw InputError(fmt::format("{}: step {} is outside 0..{} (time.steps)",
                                     c.info.file.string(), step, c.time.steps));
    if (!c.time.dt_s)
        throw InputError(fmt::format("{}: the time step in seconds is unknown (give "
                                     "reference.length_m and the freestream speed of sound)",
                                     c.info.file.string()));
    return static_cast<double>(step) * *c.time.dt_s;
}

bool StepPlacement::same_position(const StepPlacement& other) const {
    const auto close = [](const std::optional<double>& a, const std::optional<double>& b) {
        return a.has_value() == b.has_value() &&
               (!a || std::abs(*a - *b) <= position_tolerance_deg);
    };
    return close(canard_deg, other.canard_deg) && close(pitch_deg, other.pitch_deg);
}

StepPlacement step_placement(const Case& c, std::int64_t step) {
    StepPlacement p;
    p.step = step;
    p.time_s = step_time(c, step);
    if (c.motion.canards) p.canard_deg = c.motion.canards->motion.deflection_deg(p.time_s);
    if (c.motion.pitching && c.motion.pitching->treatment == PitchingSettings::Treatment::relative)
        p.pitch_deg = c.motion.pitching->motion.alpha_deg(p.time_s);
    return p;
}

namespace {

/// Moves the vertices of the components named in `names` by `move` (a rigid motion). Throws
/// InputError if a name is unknown or a moved vertex is shared with a component that stays
/// (the surface would tear), as rotate_components does.
template <int Dim, class Move> void move_components(Surface<Dim>& surface,
                                                    const std::vector<std::string>& names,
                                                    const std::string& what, Move&& move) {
    std::vector<char> moving(surface.components.size(), 0);
    for (const std::string& name : names) {
        const int k = surface.find_component(name);
        if (k < 0) throw InputError(fmt::format("{}: no component '{}'", what, name));
        moving[static_cast<std::size_t>(k)] = 1;
    }
    // 0: unused, 1: used by moving facets only, 2: used by a facet that stays.
    std::vector<char> state(surface.vertices.size(), 0);
    for (std::size_t f = 0; f < surface.facets.size(); ++f) {
        const bool moves = moving[static_cast<std::size_t>(surface.facet_component[f])] != 0;
        for (std::int32_t v : surface.facets[f]) {
            char& s = state[static_cast<std::size_t>(v)];
            s = moves ? (s == 0 ? 1 : s) : 2;
        }
    }
    for (std::size_t f = 0; f < surface.facets.size(); ++f) {
        if (!moving[static_cast<std::size_t>(surface.facet_component[f])]) continue;
        for (std::int32_t v : surface.facets[f])
            if (state[static_cast<std::size_t>(v)] == 2)
                throw InputError(fmt::format(
                    "{}: vertex {} of component '{}' is shared with a component that does not "
                    "move",
                    what, v + 1,
                    surface.components[static_cast<std::size_t>(surface.facet_component[f])].name));
    }
    for (std::size_t v = 0; v < surface.vertices.size(); ++v)
        if (state[v] == 1) surface.vertices[v] = move(surface.vertices[v]);
}

/// Renames a file part's tagged components as the case names them.
void apply_names(Triangulation& surface, const FilePart& part) {
    for (const auto& [tag, name] : part.names) {
        bool found = false;
        for (Component& component : surface.components)
            if (component.tag == tag) {
                component.name = name;
                found = true;
            }
        if (!found)
            throw InputError(fmt::format("{}: has no component tag {} (named '{}' in the case)",
                                         part.path.string(), tag, name));
    }
}

template <int Dim> Surface<Dim> build_part(const GeometryPart& part) {
    if (const auto* recipe = std::get_if<ShapeRecipe>(&part.source)) {
        if (recipe->dimension() != Dim)
            throw InputError(fmt::format("{}: shape '{}' is {}D in a {}D case", part.where,
                                         recipe->kind(), recipe->dimension(), Dim));
        if constexpr (Dim == 3)
            return build_surface_3d(*recipe);
        else
            return build_surface_2d(*recipe);
    }
    const auto& file = std::get<FilePart>(part.source);
    if constexpr (Dim == 3) {
        Triangulation surface = read_surface(file.path);
        apply_names(surface, file);
        return surface;
    } else {
        throw InputError(fmt::format("{}: {}: 2D cases take shape recipes only (no 2D surface "
                                     "file format is supported)",
                                     part.where, file.path.string()));
    }
}

} // namespace

template <int Dim> CaseSurface<Dim> assemble_case_surface(const Case& c, std::int64_t step) {
    if (c.info.dimension != Dim)
        throw std::logic_error("assemble_case_surface: dimension differs from the case's");
    CaseSurface<Dim> out;
    out.step = step;
    out.time_s = step_time(c, step);
    // Each part is checked on its own, so a message names its file (or recipe) and triangle
    // numbers as in that file. Parts may overlap one another: they are other components.
    for (const GeometryPart& part : c.geometry.parts) {
        Surface<Dim> piece = build_part<Dim>(part);
        const auto* file = std::get_if<FilePart>(&part.source);
        const std::string source = file ? file->path.filename().string()
                                        : fmt::format("{} (shape {})", part.where,
                                                      std::get<ShapeRecipe>(part.source).kind());
        SurfaceReport report = check_surface(piece, source);
        const auto facet_offset = static_cast<std::int32_t>(out.surface.facet_count());
        const auto component_offset = static_cast<std::int32_t>(out.surface.components.size());
        try {
            out.surface.append(piece);
        } catch (const InputError& e) {
            throw InputError(fmt::format("{}: {}", part.where, e.what()));
        }
        for (Shell& shell : report.shells) {
            for (auto& f : shell.facets) f += facet_offset;
            for (auto& k : shell.components) k += component_offset;
            out.report.shells.push_back(std::move(shell));
        }
        out.report.total_volume += report.total_volume;
    }
    for (const auto& [name, settings] : c.geometry.components)
        if (out.surface.find_component(name) < 0)
            throw InputError(fmt::format("{}: geometry.component.{}: no part has a component of "
                                         "that name",
                                         c.info.file.string(), name));

    const StepPlacement placement = step_placement(c, step);
    if (placement.canard_deg) {
        const CanardSettings& canards = *c.motion.canards;
        out.canard_deflection_deg = *placement.canard_deg;
        if constexpr (Dim == 3) {
            if (out.canard_deflection_deg != 0.0)
                rotate_components(out.surface, canards.components, canards.hinge.point,
                                  canards.hinge.axis, out.canard_deflection_deg);
        }
    }
    if (placement.pitch_deg) {
        // The components' own alpha(t_n) about the pitch point, through the fixed mesh. The
        // motion does the turning: its pitch point is stored as (x, 0, y) for a 2D case
        // (case.hpp), and its 2D map uses the (x, y) of that point, so the embedding is never
        // unpacked here.
        const PitchingSettings& pitching = *c.motion.pitching;
        out.pitch_deg = *placement.pitch_deg;
        const double t = placement.time_s;
        const std::string what = fmt::format("{}: motion.pitching", c.info.file.string());
        if (out.pitch_deg != 0.0)
            move_components(out.surface, pitching.components, what,
                            [&](const Vec<Dim>& x) { return pitching.motion.to_inertial(x, t); });
    }
    // Turning whole components rigidly changes no shell's validity or volume (to round-off):
    // the part checks stand.
    return out;
}

template <int Dim> void log_surface_summary(const CaseSurface<Dim>& s) {
    const char* measure = Dim == 3 ? "volume" : "area";
    spdlog::info("step {} (t = {:.6g} s): {} components, {} {}, {} vertices, {} shells", s.step,
                 s.time_s, s.surface.components.size(), s.surface.facet_count(),
                 Dim == 3 ? "triangles" : "segments", s.surface.vertex_count(),
                 s.report.shells.size());
    std::vector<std::size_t> facets(s.surface.components.size(), 0);
    for (std::int32_t c : s.surface.facet_component) ++facets[static_cast<std::size_t>(c)];
    for (std::size_t i = 0; i < s.surface.components.size(); ++i)
        spdlog::info("  component {:<14} tag {:>3}  {:>8} facets", s.surface.components[i].name,
                     s.surface.components[i].tag, facets[i]);
    for (std::size_t i = 0; i < s.report.shells.size(); ++i) {
        std::string names;
        for (std::int32_t c : s.report.shells[i].components)
            names +=
                (names.empty() ? "" : ",") + s.surface.components[static_cast<std::size_t>(c)].name;
        spdlog::info("  shell {:>3}  {} {:.12g}  ({})", i + 1, measure, s.report.shells[i].volume,
                     names);
    }
    spdlog::info("  enclosed {} (sum of shells, overlaps counted twice): {:.12g}", measure,
                 s.report.total_volume);
    if (s.canard_deflection_deg != 0.0)
        spdlog::info("  canards deflected by {:.6g} deg", s.canard_deflection_deg);
    if (s.pitch_deg != 0.0) spdlog::info("  components pitched by {:.6g} deg", s.pitch_deg);
}

template CaseSurface<2> assemble_case_surface<2>(const Case&, std::int64_t);
template CaseSurface<3> assemble_case_surface<3>(const Case&, std::int64_t);
template void log_surface_summary(const CaseSurface<2>&);
template void log_surface_summary(const CaseSurface<3>&);

} // namespace cartwheel
