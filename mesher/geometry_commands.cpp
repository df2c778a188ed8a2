#include "mesher/geometry_commands.hpp"

#include "common/casefile/case.hpp"
#include "common/config/toml_table.hpp"
#include "common/core/error.hpp"
#include "common/geometry/checks.hpp"
#include "common/geometry/surface_io.hpp"
#include "common/io/vtk_output.hpp"
#include "common/shapes/recipe.hpp"
#include "mesher/case_geometry.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

namespace cartwheel {

namespace {

template <int Dim> void write_outputs(const Surface<Dim>& surface,
                                      const std::optional<std::filesystem::path>& output,
                                      const std::optional<std::filesystem::path>& vtp) {
    if (output) {
        if constexpr (Dim == 3) {
            write_surface(*output, surface);
            spdlog::info("wrote {}", output->string());
        } else {
            throw InputError(
                fmt::format("{}: 2D surfaces are written as .vtp only (--vtp)", output->string()));
        }
    }
    if (vtp) {
        write_surface_vtp(*vtp, surface);
        spdlog::info("wrote {}", vtp->string());
    }
}

template <int Dim> void geometry_at_step(const Case& c, const GeometryRequest& request) {
    const CaseSurface<Dim> s = assemble_case_surface<Dim>(c, request.step);
    log_surface_summary(s);
    write_outputs(s.surface, request.output, request.vtp);
}

void log_report(const SurfaceReport& report, const char* measure) {
    for (std::size_t i = 0; i < report.shells.size(); ++i)
        spdlog::info("  shell {:>3}: {} facets, {} {:.12g}", i + 1, report.shells[i].facets.size(),
                     measure, report.shells[i].volume);
    spdlog::info("  enclosed {}: {:.12g}", measure, report.total_volume);
}

} // namespace

void run_geometry(const GeometryRequest& request) {
    const Case c = load_case(request.case_file);
    if (c.info.dimension == 3)
        geometry_at_step<3>(c, request);
    else
        geometry_at_step<2>(c, request);
}

void run_check(const CheckRequest& request) {
    Triangulation surface = read_surface(request.input);
    spdlog::info("{}: read as {}: {} vertices, {} triangles, {} components", request.input.string(),
                 to_string(detect_surface_format(request.input)), surface.vertex_count(),
                 surface.facet_count(), surface.components.size());
    if (request.repair) {
        const RepairLog log = repair_surface(surface);
        if (log.changes.empty()) spdlog::info("repair: nothing to change");
        for (const std::string& change : log.changes) spdlog::info("repair: {}", change);
    } else if (request.output) {
        spdlog::info("no --repair: the output is the input re-encoded");
    }
    const SurfaceReport report = check_surface(surface, request.input.filename().string());
    spdlog::info("{}: valid: watertight, outward, no self-intersection within a component",
                 request.input.string());
    log_report(report, "volume");
    write_outputs(surface, request.output, request.vtp);
}

std::string recipe_text(const std::string& kind, const std::vector<std::string>& assignments) {
    std::string text = fmt::format("shape = \"{}\"\n", kind);
    for (const std::string& word : assignments) {
        const std::size_t eq = word.find('=');
        if (eq == std::string::npos || eq == 0)
            throw InputError(fmt::format("'{}': shape parameters are given as key=value", word));
        const std::string key = word.substr(0, eq);
        const std::string value = word.substr(eq + 1);
        const std::string line = fmt::format("{} = {}\n", key, value);
        // A value that TOML cannot read (a bare word) is meant as a string.
        bool is_toml = true;
        try {
            (void)toml::parse(line);
        } catch (const toml::parse_error&) {
            is_toml = false;
        }
        text += is_toml ? line : fmt::format("{} = \"{}\"\n", key, value);
    }
    return text;
}

void run_shape(const ShapeRequest& request) {
    const std::string text = recipe_text(request.kind, request.assignments);
    toml::table document = TomlTable::parse_text(text, "command line");
    TomlTable table(document, "");
    const ShapeRecipe recipe = parse_shape_recipe(table);
    const std::string source = "shape " + request.kind;
    if (recipe.dimension() == 3) {
        const Triangulation surface = build_surface_3d(recipe);
        spdlog::info("{}: {} vertices, {} triangles, components: {}", source,
                     surface.vertex_count(), surface.facet_count(),
                     fmt::join(recipe.component_names(), ", "));
        log_report(check_surface(surface, source), "volume");
        write_outputs(surface, request.output, request.vtp);
    } else {
        const Polyline surface = build_surface_2d(recipe);
        spdlog::info("{}: {} vertices, {} segments", source, surface.vertex_count(),
                     surface.facet_count());
        log_report(check_surface(surface, source), "area");
        write_outputs(surface, request.output, request.vtp);
    }
}

std::string shape_kind_list() {
    std::string out;
    for (const auto& [kind, description] : shape_kinds())
        out += fmt::format("  {:<20} {}\n", kind, description);
    return out;
}

} // namespace cartwheel
