// load_case: reads the sections in dependency order, then the cross-checks between them.
#include "common/casefile/readers.hpp"

#include <algorithm>
#include <array>

#include <fmt/format.h>

namespace cartwheel {

using namespace casefile_detail;

namespace {

constexpr std::array<std::string_view, 10> sections = {
    "case",      "geometry", "domain", "refine", "freestream",
    "reference", "motion",   "time",   "solver", "output"};

TomlTable section(TomlTable& root, std::string_view name) {
    if (!root.has(name)) root.fail("", fmt::format("missing section [{}]", name));
    return root.table(name);
}

std::optional<TimeScale> time_scale(TomlTable& freestream, TomlTable& reference,
                                    const Freestream& f, const ReferenceSettings& r) {
    const bool has_speed = f.speed_of_sound_m_s.has_value();
    const bool has_length = r.length_m.has_value();
    if (has_speed && !has_length)
        reference.fail("", "missing key 'length_m': the time scale needs the reference length "
                           "in metres besides the freestream's speed of sound");
    if (has_length && !has_speed)
        freestream.fail("", "missing key 'speed_of_sound_m_s' or 'temperature_k': the time "
                            "scale needs them besides reference.length_m");
    if (!has_speed) return std::nullopt;
    return TimeScale(f.mach, *f.speed_of_sound_m_s, *r.length_m);
}

} // namespace

Case load_case(const std::filesystem::path& file) {
    const toml::table document = TomlTable::parse_file(file.string());
    TomlTable root(document, "");
    // Unknown sections first: a misspelt [freestrem] should not be reported as missing.
    for (const std::string& key : root.keys())
        if (std::find(sections.begin(), sections.end(), key) == sections.end())
            root.fail(key, fmt::format("unknown section (known: {})", fmt::join(sections, ", ")));

    Case c;
    TomlTable case_table = section(root, "case");
    c.info = read_case_info(case_table, file);
    const int dim = c.info.dimension;

    TomlTable freestream = section(root, "freestream");
    c.freestream = read_freestream(freestream, dim);
    TomlTable reference = section(root, "reference");
    c.reference = read_reference(reference, dim);
    c.time_scale = time_scale(freestream, reference, c.freestream, c.reference);

    TomlTable geometry = section(root, "geometry");
    c.geometry = read_geometry(geometry, c.info);
    geometry.finish();

    TomlTable domain = section(root, "domain");
    c.domain = read_domain(domain, dim);
    for (TomlTable& region : root.tables("refine"))
        c.refine.push_back(read_refine_region(region, c.domain, dim));

    MotionContext context;
    context.dimension = dim;
    for (const GeometryPart& part : c.geometry.parts)
        for (const std::string& name : part.component_names()) context.components.insert(name);
    context.time_scale = c.time_scale;
    context.time_scale_hint =
        "freestream.speed_of_sound_m_s (or freestream.temperature_k) and reference.length_m";
    if (auto motion = root.optional_table("motion")) c.motion = read_motion(*motion, context);

    std::optional<TomlTable> time = root.optional_table("time");
    if (!time && c.motion.time_dependent())
        root.fail("", "missing section [time]: the case's motion needs time.mode = \"unsteady\"");
    c.time = read_time(time, c.motion, c.time_scale, context.time_scale_hint);

    std::optional<TomlTable> solver = root.optional_table("solver");
    c.solver = read_solver(solver);

    std::optional<TomlTable> output = root.optional_table("output");
    c.output = read_output(output, c.info);

    root.finish();
    return c;
}

} // namespace cartwheel
