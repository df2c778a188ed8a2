// [geometry], [domain] and [[refine]].
#include "common/casefile/readers.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>

#include <fmt/format.h>

namespace cartwheel::casefile_detail {

namespace {

constexpr std::array<std::string_view, 5> surface_formats = {".tri", ".stl", ".off", ".obj",
                                                             ".ply"};
constexpr std::array<std::string_view, 6> face_names = {"xlo", "xhi", "ylo", "yhi", "zlo", "zhi"};

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
}

void check_name(TomlTable& t, std::string_view key, const std::string& name) {
    if (name.empty()) t.fail(key, "a component name must not be empty");
}

/// `names = ["cap", "body"]` (tags 1, 2, ...) or `names = { 1 = "cap", 2 = "body" }`.
std::map<std::int32_t, std::string> read_names(TomlTable& part) {
    std::map<std::int32_t, std::string> names;
    if (!part.has("names")) return names;
    if (part.is_array("names")) {
        const std::vector<std::string> list = part.strings("names");
        for (std::size_t i = 0; i < list.size(); ++i) {
            check_name(part, "names", list[i]);
            names[static_cast<std::int32_t>(i + 1)] = list[i];
        }
    } else if (part.is_table("names")) {
        TomlTable table = part.table("names");
        for (const std::string& key : table.keys()) {
            std::int32_t tag = 0;
            const auto [end, ec] = std::from_chars(key.data(), key.data() + key.size(), tag);
            if (ec != std::errc() || end != key.data() + key.size() || tag < 0)
                table.fail(key, "a component tag must be a non-negative integer");
            names[tag] = table.string(key);
            check_name(table, key, names[tag]);
        }
        table.finish();
    } else {
        part.fail("names", "expected a list of names or a table { tag = \"name\" }");
    }
    std::set<std::string> seen;
    for (const auto& [tag, name] : names)
        if (!seen.insert(name).second)
            part.fail("names", fmt::format("component name '{}' given twice", name));
    return names;
}

FilePart read_file_part(TomlTable& part, const CaseInfo& info) {
    FilePart f;
    std::filesystem::path path = part.string("file");
    if (path.empty()) part.fail("file", "must not be empty");
    if (path.is_relative()) path = info.folder / path;
    f.path = path.lexically_normal();
    const std::string ext = lower(f.path.extension().string());
    if (std::find(surface_formats.begin(), surface_formats.end(), ext) == surface_formats.end())
        part.fail("file", fmt::format("unknown surface format '{}': use {}", ext,
                                      fmt::join(surface_formats, ", ")));
    if (!std::filesystem::is_regular_file(f.path))
        part.fail("file", fmt::format("no such file: {}", f.path.string()));
    f.names = read_names(part);
    part.finish();
    return f;
}

ComponentSettings read_component_settings(TomlTable& t, const ComponentSettings& defaults) {
    ComponentSettings s;
    s.max_level = read_level(t, "max_level", defaults.max_level);
    s.min_level = read_level(t, "min_level", std::min(defaults.min_level, s.max_level));
    if (s.min_level > s.max_level)
        t.fail("min_level", fmt::format("must be <= max_level = {}", s.max_level));
    return s;
}

} // namespace

GeometrySettings read_geometry(TomlTable& t, const CaseInfo& info) {
    GeometrySettings g;
    if (!t.has("max_level")) t.fail("", "missing key 'max_level'");
    g.defaults.max_level = read_level(t, "max_level", 0);
    g.defaults.min_level = read_level(t, "min_level", 0);
    if (g.defaults.min_level > g.defaults.max_level)
        t.fail("min_level", fmt::format("must be <= max_level = {}", g.defaults.max_level));
    g.feature_levels = static_cast<int>(t.integer_or("feature_levels", 1, Range::between(0, 4)));
    g.feature_angle_deg = t.number_or("feature_angle_deg", 10.0, Range{0.0, 180.0, true, true});
    g.buffer_layers = static_cast<int>(t.integer_or("buffer_layers", 1, Range::between(0, 8)));

    std::map<std::string, std::string> producer; // component name -> where it comes from
    std::vector<TomlTable> parts = t.tables("part");
    if (parts.empty()) t.fail("", "needs at least one [[geometry.part]]");
    for (TomlTable& part : parts) {
        GeometryPart p;
        p.where = part.where("");
        const bool is_file = part.has("file"), is_shape = part.has("shape");
        if (is_file && is_shape) part.fail("shape", "a part is either a file or a shape");
        if (!is_file && !is_shape) part.fail("", "needs either file = \"...\" or shape = \"...\"");
        std::string_view key = is_file ? "file" : "shape";
        if (is_file) {
            p.source = read_file_part(part, info);
        } else {
            ShapeRecipe recipe = parse_shape_recipe(part); // consumes and checks every key
            if (recipe.dimension() != info.dimension)
                part.fail("shape", fmt::format("a {}D shape in a {}D case", recipe.dimension(),
                                               info.dimension));
            p.source = std::move(recipe);
        }
        for (const std::string& name : p.component_names()) {
            auto [it, fresh] = producer.emplace(name, part.path());
            if (!fresh)
                part.fail(key, fmt::format("component '{}' is also produced by {}: component "
                                           "names must be unique",
                                           name, it->second));
        }
        g.parts.push_back(std::move(p));
    }

    if (auto components = t.optional_table("component")) {
        for (const std::string& name : components->keys()) {
            if (!producer.count(name)) {
                std::vector<std::string> known;
                for (const auto& kv : producer) known.push_back(kv.first);
                components->fail(name, fmt::format("no part produces a component named '{}' "
                                                   "(known: {})",
                                                   name, fmt::join(known, ", ")));
            }
            TomlTable c = components->table(name);
            g.components[name] = read_component_settings(c, g.defaults);
            c.finish();
        }
        components->finish();
    }
    return g;
}

DomainSettings read_domain(TomlTable& t, int dim) {
    DomainSettings d;
    d.lo = read_point(t, "lo", dim);
    d.hi = read_point(t, "hi", dim);
    for (int i = 0; i < dim; ++i)
        if (!(d.hi[i] > d.lo[i]))
            t.fail("hi", fmt::format("hi[{0}] = {1} must be > lo[{0}] = {2}", i, d.hi[i], d.lo[i]));
    const std::vector<std::int64_t> cells =
        t.integers("root_cells", static_cast<std::size_t>(dim), Range::between(1, 4096));
    for (int i = 0; i < dim; ++i)
        d.root_cells[static_cast<std::size_t>(i)] =
            static_cast<int>(cells[static_cast<std::size_t>(i)]);
    d.base_level = read_level(t, "base_level", 0);
    if (t.has("symmetry")) {
        for (const std::string& face : t.strings("symmetry")) {
            const auto end = face_names.begin() + 2 * dim;
            const auto it = std::find(face_names.begin(), end, face);
            if (it == end)
                t.fail("symmetry", fmt::format("unknown face '{}': use {}", face,
                                               fmt::join(face_names.begin(), end, ", ")));
            d.symmetry[static_cast<std::size_t>(it - face_names.begin())] = true;
        }
    }
    t.finish();
    return d;
}

RefineRegion read_refine_region(TomlTable& t, const DomainSettings& domain, int dim) {
    RefineRegion r;
    r.where = t.where("");
    const std::string kind = t.choice("kind", {"box", "cylinder", "cone", "shell"});
    if (kind == "box") {
        r.kind = RefineRegion::Kind::box;
        r.lo = read_point(t, "lo", dim);
        r.hi = read_point(t, "hi", dim);
        for (int i = 0; i < dim; ++i)
            if (!(r.hi[i] > r.lo[i]))
                t.fail("hi",
                       fmt::format("hi[{0}] = {1} must be > lo[{0}] = {2}", i, r.hi[i], r.lo[i]));
    } else {
        r.start = read_point(t, "start", dim);
        r.end = read_point(t, "end", dim);
        if ((r.end - r.start).norm() == 0.0) t.fail("end", "must differ from start");
        if (kind == "cylinder") {
            r.kind = RefineRegion::Kind::cylinder;
            r.radius_start = r.radius_end = t.number("radius", Range::positive());
        } else if (kind == "cone") {
            r.kind = RefineRegion::Kind::cone;
            r.radius_start = t.number("start_radius", Range::non_negative());
            r.radius_end = t.number("end_radius", Range::non_negative());
            if (r.radius_start == 0.0 && r.radius_end == 0.0)
                t.fail("end_radius", "a cone needs a positive radius at one end at least");
        } else {
            r.kind = RefineRegion::Kind::shell;
            r.inner_radius = t.number("inner_radius", Range::non_negative());
            r.radius_start = r.radius_end = t.number("outer_radius", Range::positive());
            if (!(r.radius_start > r.inner_radius))
                t.fail("outer_radius", fmt::format("must be > inner_radius = {}", r.inner_radius));
        }
    }
    exclusive(t, "level", "cell_size");
    if (t.has("level")) {
        r.level = read_level(t, "level", 0);
    } else if (t.has("cell_size")) {
        r.cell_size = t.number("cell_size", Range::positive());
        r.level = domain.level_for_cell_size(*r.cell_size);
        if (r.level > max_refinement_level)
            t.fail("cell_size",
                   fmt::format("needs level {} (root cells {:.6g}), beyond the "
                               "deepest level {}",
                               r.level, domain.root_cell_size(), max_refinement_level));
    } else {
        t.fail("", "needs either level or cell_size");
    }
    t.finish();
    return r;
}

} // namespace cartwheel::casefile_detail
