#pragma once
/// \file
/// Restart files (container kind "restart"): the conserved state of every fine cell, the
/// cycle reached, the reference residual of the convergence criterion and the forces and
/// history tables so far, bound to the mesh they belong to by its content id. Resuming from
/// one reproduces the uninterrupted run bit for bit (the solver's arithmetic is deterministic).

#include "solver/physics/gas.hpp"

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace cartwheel {

template <int Dim> struct RestartData {
    std::string case_name;
    std::uint64_t mesh_id = 0;
    std::int64_t cycle = 0;            ///< cycles done
    double reference_residual = 0.0;   ///< density residual of the first cycle
    std::vector<Conserved<Dim>> state; ///< per fine cell
    std::string forces_csv;            ///< the tables so far (CsvTable::text)
    std::string history_csv;
    /// Dual time only (empty when steady): the state of the step before `state`, its time
    /// level (BDF2 needs both), and the times of the two (solver units). `cycle` then counts
    /// physical steps.
    std::vector<Conserved<Dim>> previous_state;
    double time = 0.0;          ///< time of `state`
    double previous_time = 0.0; ///< time of `previous_state`
    std::string steps_csv;      ///< dual time: the per-step table so far
    /// Dual time with a free roll: its levels n and n-1 (solver/unsteady/free_roll_coupling.hpp,
    /// FreeRollCoupling::record); empty otherwise.
    std::vector<double> free_roll;
};

/// Writes atomically.
template <int Dim>
void write_restart(const std::filesystem::path& path, const RestartData<Dim>& data);

/// Reads and checks: kind, dimension, checksums; refuses (InputError, one line) a restart of
/// another case, of another mesh (content id) or with another cell count.
/// What a restart file is, read without checking it against a mesh (a premeshed run needs it
/// to know which step's mesh the restart belongs to).
struct RestartHeader {
    std::int64_t cycle = 0; ///< cycles (steady) or physical steps (dual time) done
    bool dual_time = false; ///< it holds a second time level
};
RestartHeader read_restart_header(const std::filesystem::path& path, int dimension);
template <int Dim> RestartData<Dim> read_restart(const std::filesystem::path& path,
                                                 const std::string& case_name,
                                                 std::uint64_t mesh_id, std::size_t cells);

} // namespace cartwheel
