#include "solver/output/restart.hpp"

#include "common/core/error.hpp"
#include "common/io/container.hpp"

#include <fmt/format.h>

#include <cstring>

namespace cartwheel {

namespace {

std::span<const std::byte> text_bytes(const std::string& s) {
    return std::as_bytes(std::span<const char>(s.data(), s.size()));
}

std::string bytes_text(const std::vector<std::byte>& b) {
    return std::string(reinterpret_cast<const char*>(b.data()), b.size());
}

template <int Dim> std::vector<double> flattened(const std::vector<Conserved<Dim>>& state) {
    constexpr int n = Dim + 2;
    std::vector<double> flat(state.size() * n);
    for (std::size_t i = 0; i < state.size(); ++i)
        for (int e = 0; e < n; ++e) flat[i * n + static_cast<std::size_t>(e)] = state[i][e];
    return flat;
}

template <int Dim> std::vector<Conserved<Dim>> unflattened(const std::vector<double>& flat) {
    constexpr int n = Dim + 2;
    std::vector<Conserved<Dim>> state(flat.size() / n);
    for (std::size_t i = 0; i < state.size(); ++i)
        for (int e = 0; e < n; ++e) state[i][e] = flat[i * n + static_cast<std::size_t>(e)];
    return state;
}

} // namespace

template <int Dim>
void write_restart(const std::filesystem::path& path, const RestartData<Dim>& data) {
    const std::vector<double> flat = flattened<Dim>(data.state);
    const std::vector<std::int64_t> cycle{data.cycle};
    const std::vector<double> reference{data.reference_residual};
    const std::vector<std::uint64_t> mesh{data.mesh_id};
    ContainerWriter writer(ContainerKind::restart, Dim);
    writer.set_metadata("program", "solver");
    writer.set_metadata("case", data.case_name);
    writer.add_array("state", flat);
    writer.add_array("cycle", cycle);
    writer.add_array("reference_residual", reference);
    writer.add_array("mesh_id", mesh);
    writer.add_bytes("forces_csv", text_bytes(data.forces_csv));
    writer.add_bytes("history_csv", text_bytes(data.history_csv));
    // The writer refers to the arrays until write(): they must live until then.
    const std::vector<double> previous = flattened<Dim>(data.previous_state);
    const std::vector<double> times{data.time, data.previous_time};
    if (!data.previous_state.empty()) {
        writer.add_array("previous_state", previous);
        writer.add_array("times", times);
        writer.add_bytes("steps_csv", text_bytes(data.steps_csv));
    }
    if (!data.free_roll.empty()) writer.add_array("free_roll", data.free_roll);
    writer.write(path);
}

RestartHeader read_restart_header(const std::filesystem::path& path, int dimension) {
    ContainerReader reader(path, ContainerKind::restart, dimension);
    const auto cycle = reader.array<std::int64_t>("cycle");
    if (cycle.size() != 1)
        throw InputError(fmt::format("{}: malformed restart (cycle)", path.string()));
    return {cycle.front(), reader.has("previous_state")};
}

template <int Dim> RestartData<Dim> read_restart(const std::filesystem::path& path,
                                                 const std::string& case_name,
                                                 std::uint64_t mesh_id, std::size_t cells) {
    constexpr int n = Dim + 2;
    ContainerReader reader(path, ContainerKind::restart, Dim);
    RestartData<Dim> data;
    data.case_name = reader.metadata("case");
    if (data.case_name != case_name)
        throw InputError(fmt::format("{}: is a restart of case '{}', not of '{}'", path.string(),
                                     data.case_name, case_name));
    const auto mesh = reader.array<std::uint64_t>("mesh_id");
    data.mesh_id = mesh.empty() ? 0 : mesh.front();
    if (data.mesh_id != mesh_id)
        throw InputError(fmt::format("{}: was written on another mesh (content id {:016x}, this "
                                     "mesh is {:016x})",
                                     path.string(), data.mesh_id, mesh_id));
    const auto flat = reader.array<double>("state");
    if (flat.size() != cells * n)
        throw InputError(fmt::format("{}: holds {} cells, the mesh has {}", path.string(),
                                     flat.size() / n, cells));
    data.state.resize(cells);
    for (std::size_t i = 0; i < cells; ++i)
        for (int e = 0; e < n; ++e) data.state[i][e] = flat[i * n + static_cast<std::size_t>(e)];
    const auto cycle = reader.array<std::int64_t>("cycle");
    const auto reference = reader.array<double>("reference_residual");
    if (cycle.size() != 1 || reference.size() != 1)
        throw InputError(fmt::format("{}: malformed restart (cycle)", path.string()));
    data.cycle = cycle.front();
    data.reference_residual = reference.front();
    data.forces_csv = bytes_text(reader.bytes("forces_csv"));
    data.history_csv = bytes_text(reader.bytes("history_csv"));
    if (reader.has("previous_state")) {
        const auto previous = reader.array<double>("previous_state");
        const auto times = reader.array<double>("times");
        if (previous.size() != cells * n || times.size() != 2)
            throw InputError(fmt::format("{}: malformed restart (previous state)", path.string()));
        data.previous_state = unflattened<Dim>(previous);
        data.time = times[0];
        data.previous_time = times[1];
        if (reader.has("steps_csv")) data.steps_csv = bytes_text(reader.bytes("steps_csv"));
        if (reader.has("free_roll")) data.free_roll = reader.array<double>("free_roll");
    }
    return data;
}

template void write_restart(const std::filesystem::path&, const RestartData<2>&);
template void write_restart(const std::filesystem::path&, const RestartData<3>&);
template RestartData<2> read_restart(const std::filesystem::path&, const std::string&,
                                     std::uint64_t, std::size_t);
template RestartData<3> read_restart(const std::filesystem::path&, const std::string&,
                                     std::uint64_t, std::size_t);

} // namespace cartwheel
