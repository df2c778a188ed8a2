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

} // namespace

template <int Dim>
void write_restart(const std::filesystem::path& path, const RestartData<Dim>& data) {
    constexpr int n = Dim + 2;
    std::vector<double> flat(data.state.size() * n);
    for (std::size_t i = 0; i < data.state.size(); ++i)
        for (int e = 0; e < n; ++e) flat[i * n + static_cast<std::size_t>(e)] = data.state[i][e];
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
    writer.write(path);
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
    return data;
}

template void write_restart(const std::filesystem::path&, const RestartData<2>&);
template void write_restart(const std::filesystem::path&, const RestartData<3>&);
template RestartData<2> read_restart(const std::filesystem::path&, const std::string&,
                                     std::uint64_t, std::size_t);
template RestartData<3> read_restart(const std::filesystem::path&, const std::string&,
                                     std::uint64_t, std::size_t);

} // namespace cartwheel
