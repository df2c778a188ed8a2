#pragma once
/// \file
/// The case file (`case.toml`) as a plain struct: one struct per section. The keys, their
/// types, defaults and ranges are documented for users in docs/case-file.md (the single place
/// users look); this header documents the fields as the stages see them.
///
/// Conventions: frames and signs of common/motion/frames.hpp; lengths in geometry units
/// (the units of the surface files and shape recipes; the reference length D for the rolling
/// missile), except where a name ends in _m (metres). Angles in degrees, times in seconds,
/// frequencies in Hz, unless a name says _nd (non-dimensional: time in units of
/// reference.length / V_inf). 2D cases store their points and sizes in Vec3 fields as
/// (x, y, 0) and root cell counts as (nx, ny, 1).
///
/// load_case reads everything strictly: unknown keys, wrong types, out-of-range values and
/// failed cross-checks are InputErrors of one line naming file:line and the dotted key.

#include "common/core/vec.hpp"
#include "common/motion/actuator.hpp"
#include "common/motion/canard_motion.hpp"
#include "common/motion/pitching.hpp"
#include "common/motion/roll.hpp"
#include "common/motion/time_scale.hpp"
#include "common/shapes/recipe.hpp"

#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace cartwheel {

/// Deepest refinement level a case may ask for (a root cell halved this many times); 21 keeps
/// 3D Morton keys of (level, coordinates) within 64 bits.
inline constexpr int max_refinement_level = 21;

/// [case]
struct CaseInfo {
    std::string name;             ///< free text, non-empty; used in output file names
    int dimension = 3;            ///< 2 (quadtree, polylines) or 3 (octree, triangulations)
    std::filesystem::path file;   ///< the case file, absolute
    std::filesystem::path folder; ///< its folder: relative paths in the case resolve here
};

/// A part read from a surface file.
struct FilePart {
    std::filesystem::path path; ///< absolute; exists; .tri/.stl/.off/.obj/.ply
    /// Names of the file's component tags (tag -> name); tags not listed keep the reader's
    /// default name ("component_<tag>") and cannot be given settings in the case file.
    std::map<std::int32_t, std::string> names;
};

/// [[geometry.part]]: a surface file or a shape recipe.
struct GeometryPart {
    std::variant<FilePart, ShapeRecipe> source;
    std::string where; ///< "case.toml:12: geometry.part[0]", for later stages' messages
    /// The component names this part is known to produce: all of a recipe's, the named tags
    /// of a file.
    std::vector<std::string> component_names() const;
};

/// Surface refinement of one component: every cell the component cuts is refined to
/// max_level, and no cell next to it is coarser than min_level.
struct ComponentSettings {
    int max_level = 0; ///< [0, max_refinement_level]
    int min_level = 0; ///< [0, max_level]
};

/// [geometry]
struct GeometrySettings {
    std::vector<GeometryPart> parts; ///< at least one
    ComponentSettings defaults;      ///< [geometry] max_level, min_level
    /// Extra levels beyond max_level where the surface normals in a cell turn by more than
    /// feature_angle_deg (sharp edges, strong curvature); 0 disables. [0, 4].
    int feature_levels = 1;
    double feature_angle_deg = 10.0; ///< (0, 180)
    int buffer_layers = 1;           ///< same-level layers around refined cells, [0, 8]
    std::map<std::string, ComponentSettings> components; ///< [geometry.component.NAME]
    /// The settings of component `name`: its own table's, else the defaults.
    const ComponentSettings& settings_for(const std::string& name) const;
};

/// [domain]: the root box of the octree (quadtree in 2D).
struct DomainSettings {
    Vec3 lo = Vec3::Zero();                 ///< lower corner, geometry units
    Vec3 hi = Vec3::Zero();                 ///< upper corner, > lo on every axis
    std::array<int, 3> root_cells{1, 1, 1}; ///< level-0 cells along x, y, z (1 along z in 2D)
    int base_level = 0;                     ///< the whole box is refined at least to this level
    /// Faces that are symmetry planes (slip walls), indexed 2 axis + (0 lo, 1 hi): xlo, xhi,
    /// ylo, yhi, zlo, zhi. Every other face is far field.
    std::array<bool, 6> symmetry{};
    /// Largest edge of a level-0 cell, geometry units.
    double root_cell_size() const;
    /// The coarsest level whose cells (largest edge) are no larger than `cell_size`.
    int level_for_cell_size(double cell_size) const;
};

/// [[refine]]: a region whose cells are refined to at least `level`.
struct RefineRegion {
    enum class Kind { box, cylinder, cone, shell };
    Kind kind = Kind::box;
    Vec3 lo = Vec3::Zero(), hi = Vec3::Zero(); ///< box corners
    /// Axis of a cylinder, cone or shell from `start` to `end`. A point belongs to the region
    /// if its projection on the axis falls between start and end and its distance r from the
    /// axis has inner_radius <= r <= outer radius, the outer radius varying linearly from
    /// radius_start to radius_end (equal for a cylinder and a shell). In 2D the "distance
    /// from the axis" is to the axis line, so these are strips and trapezoids.
    Vec3 start = Vec3::Zero(), end = Vec3::Zero();
    double radius_start = 0.0;
    double radius_end = 0.0;
    double inner_radius = 0.0;       ///< > 0 for a shell only
    int level = 0;                   ///< target level (resolved from cell_size if given)
    std::optional<double> cell_size; ///< the cell size asked for, geometry units
    std::string where;               ///< "case.toml:40: refine[2]"
    /// True if x is inside the region (boundary included).
    bool contains(const Vec3& x) const;
};

/// [freestream]
struct Freestream {
    double mach = 0.0;      ///< > 0
    double alpha_deg = 0.0; ///< angle of attack, degrees, [-90, 90]
    double beta_deg = 0.0;  ///< sideslip, degrees, [-90, 90]; 0 in 2D
    double gamma = 1.4;     ///< ratio of specific heats, > 1
    /// Freestream speed of sound, m/s: given, or sqrt(gamma R T) from temperature_k.
    std::optional<double> speed_of_sound_m_s;
    std::optional<double> temperature_k;    ///< static temperature, K, if given
    double gas_constant = air_gas_constant; ///< R, J/(kg K), used with temperature_k
    /// Unit freestream velocity in the body frame at zero roll and pitch:
    /// (cos a cos b, -sin b, sin a cos b) in 3D, (cos a, sin a, 0) in 2D. Positive alpha puts
    /// the flow onto the lower (-z) side, positive beta comes from starboard (+y).
    Vec3 direction(int dimension) const;
};

/// [reference]: for force and moment coefficients, and the time scale.
struct ReferenceSettings {
    double area = 0.0;   ///< geometry units^2 (in 2D: per unit span, default = length)
    double length = 0.0; ///< geometry units, > 0
    /// The reference length in metres (the body diameter D, the chord c), for the time scale.
    std::optional<double> length_m;
    Vec3 moment_centre = Vec3::Zero(); ///< geometry units, body frame
};

/// [motion.canards]: components deflected about a hinge line.
struct CanardSettings {
    enum class Mode { fixed, schedule, table };
    std::vector<std::string> components; ///< the canards, each a known component name
    CanardHinge hinge;                   ///< body frame; axis normalised
    ActuatorLimits actuator;             ///< max_deg, travel_time_s (0 if not given)
    Mode mode = Mode::fixed;
    double fixed_deg = 0.0;  ///< Mode::fixed: the deflection, degrees
    DitherSchedule schedule; ///< Mode::schedule: the events as given
    /// Roll + exact periodic deflection profile + hinge: delta(t) for every mode.
    CanardMotion motion;
};

/// [motion.pitching]
struct PitchingSettings {
    /// domain: the whole mesh pitches rigidly (ALE flux, no remeshing);
    /// relative: `components` pitch through a fixed mesh (premeshed steps, remap).
    enum class Treatment { domain, relative };
    PitchingMotion motion; ///< its pitch point is 3D; a 2D case's (x, y) is stored as (x, 0, y)
    Treatment treatment = Treatment::domain;
    std::vector<std::string> components; ///< relative treatment only
};

/// [motion.roll] free = true: a one-degree-of-freedom free roll. The roll rate is not
/// prescribed but integrated in time from the rolling moment about the roll axis
/// (common/motion/free_roll.hpp, solver/unsteady/free_roll_coupling.hpp); MotionSettings::roll
/// then holds the roll at t = 0 (phi0_deg, the initial rate, the axis), which is also what
/// steps_per_revolution and revolutions refer to.
struct FreeRollSettings {
    /// The roll inertia about the roll axis, non-dimensional: I_xx / (rho_inf L_ref^5), L_ref
    /// the reference length (reference.length_m in metres), > 0. The roll equation in
    /// reduced units (p* = p L_ref / V_inf, t* = t V_inf / L_ref, S* = S_ref / L_ref^2) is
    /// dp*/dt* = C_l S* / (2 inertia_nd), with C_l about the roll axis.
    double inertia_nd = 0.0;
};

/// [motion]: everything that moves. The roll and a domain pitching are rigid motions of the
/// whole domain (at most one of them); canards and relative pitching move components.
struct MotionSettings {
    std::optional<RollMotion> roll;
    /// Present when the roll is free (roll is then present too; no pitching, canards fixed).
    std::optional<FreeRollSettings> free_roll;
    std::optional<CanardSettings> canards;
    std::optional<PitchingSettings> pitching;
    /// True if anything depends on time (roll, pitching, scheduled or tabulated canards).
    bool time_dependent() const;
};

/// [time]
struct TimeSettings {
    enum class Mode { steady, unsteady };
    enum class Scheme { bdf1, bdf2 };
    Mode mode = Mode::steady;
    // steady
    int cycles = 2000;          ///< multigrid cycle cap
    double residual_drop = 6.0; ///< stop when the residual fell this many orders of magnitude
    /// Stop as diverged when the density residual is this many orders above the first cycle's.
    double divergence_orders = 8.0;
    /// Also stop once the loads have settled (a Cauchy criterion, as SU2's): every total load
    /// coefficient within loads_tolerance (its largest minus its smallest value) over the last
    /// loads_window cycles of the run. 0: off.
    int loads_window = 0;
    double loads_tolerance = 1e-4;
    // unsteady
    /// [time.static]: the stopping rules of the case's sequential-static solves (`solver
    /// --static-step`: the airframe held where a step has it, solved steady), with the keys and
    /// defaults of a steady case's cycles, residual_drop, divergence_orders, loads_window and
    /// loads_tolerance.
    struct StaticSolve {
        int cycles = 2000;
        double residual_drop = 6.0;
        double divergence_orders = 8.0;
        int loads_window = 0;
        double loads_tolerance = 1e-4;
    };
    StaticSolve static_solve;
    Scheme scheme = Scheme::bdf2;
    double dt_nd = 0.0;               ///< physical time step, units of reference.length / V_inf
    std::optional<double> dt_s;       ///< the same in seconds (when the time scale is known)
    std::int64_t steps = 0;           ///< number of physical time steps
    int inner_cycles = 50;            ///< multigrid cycle cap per physical step
    double inner_residual_drop = 3.0; ///< orders of magnitude per physical step
    /// Also end a step once its loads have settled: every total load coefficient within
    /// inner_loads_tolerance (largest minus smallest) over its last inner_loads_window inner
    /// cycles. 0: off.
    int inner_loads_window = 0;
    double inner_loads_tolerance = 1e-4;
    /// The start of each step's pseudo-time iteration: Q^n, or 2 Q^n - Q^{n-1}.
    enum class Predictor { previous, linear };
    Predictor predictor = Predictor::previous;
    /// BDF2 on a step whose mesh changed (premeshed): Q^{n-1} carried by both operators
    /// (bdf2), or BDF1 there (bdf1).
    enum class AfterRemap { bdf2, bdf1 };
    AfterRemap after_remap = AfterRemap::bdf2;
    /// A run is periodic once every total load coefficient over its last period (revolution,
    /// pitch cycle) repeats the period before within this (coefficient units).
    double periodic_tolerance = 1e-3;
    bool stop_when_periodic = false; ///< end the run once periodic
};

/// [solver]: the numerical method (docs/case-file.md). Names are checked here; the solver
/// maps them to its own types.
struct SolverSettings {
    std::string flux = "van_leer"; ///< "van_leer" (the paper's ALE splitting) or "hllc"
    int order = 2;                 ///< spatial order: 1 or 2
    std::string limiter =
        "venkatakrishnan";          ///< venkatakrishnan, van_albada, barth_jespersen, minmod, none
    double venkatakrishnan_k = 5.0; ///< Venkatakrishnan's K (> 0)
    /// Density and pressure reconstructed anywhere in a cell stay at or above this fraction of
    /// the cell's own, in [0, 1) (0: no floor; solver/reconstruction/limiters.hpp).
    double positivity_floor = 0.5;
    std::optional<double> cfl; ///< pseudo-time CFL number of the smoother (default per dimension)
    /// The smoother's CFL number in control volumes with a wall (cut cells); unset: cfl.
    std::optional<double> wall_cfl;
    std::vector<double> rk_coefficients{0.0695, 0.1602, 0.2898, 0.5060, 1.0}; ///< stage alphas
    int multigrid_levels = 0;   ///< levels used, the fine one included; 0: all in the mesh
    std::string cycle = "W";    ///< "V" or "W"
    int pre_smoothing = 2;      ///< RK steps before restriction, per level
    int post_smoothing = 0;     ///< RK steps after prolongation, per level
    int coarsest_smoothing = 2; ///< RK steps on the coarsest level
    /// Factor in (0, 1] on the coarse-grid correction (solver/multigrid/multigrid.hpp).
    double correction_damping = 1.0;
    /// Implicit smoothing of the corrections into the coarse levels, epsilon in [0, 10]
    /// (0: off; solver/multigrid/multigrid.hpp).
    double correction_smoothing = 0.0;
    /// Cut cells with a fluid volume below this fraction of their leaf box are solved merged
    /// into a neighbour (solver/mesh/small_cell_merging.hpp); 0: no merging; unset: the
    /// solver's default for the dimension (0.1 in 3D, none in 2D).
    std::optional<double> small_cell_fraction;
    bool full_multigrid = false;    ///< start by converging on the coarse levels first
    int full_multigrid_cycles = 20; ///< cycles per coarse level of the full-multigrid start
};

/// [output]
struct OutputSettings {
    enum class Frame { inertial, body };
    std::filesystem::path folder;  ///< absolute (default: <case folder>/out)
    int vtk_every = 0;             ///< VTK snapshot every N steps (cycles if steady); 0: final only
    bool vtk_volume = true;        ///< write the volume .vtu
    bool vtk_surface = true;       ///< write the surface .vtp (with Cp)
    Frame frame = Frame::inertial; ///< coordinates of the snapshots
    int restart_every = 0;         ///< restart file every N steps; 0: final only
};

/// A whole case.
struct Case {
    CaseInfo info;
    GeometrySettings geometry;
    DomainSettings domain;
    std::vector<RefineRegion> refine;
    Freestream freestream;
    ReferenceSettings reference;
    MotionSettings motion;
    TimeSettings time;
    SolverSettings solver;
    OutputSettings output;
    /// reference.length_m / V_inf, when the speed of sound (or temperature) and
    /// reference.length_m are given; required by every time-dependent motion.
    std::optional<TimeScale> time_scale;
};

/// Reads and checks a case file. Throws InputError (one line: file:line: key: reason) on the
/// first problem: TOML syntax, unknown key, wrong type, value out of range, or a failed
/// cross-check (vector sizes vs dimension, unknown component names, lo >= hi, deflections
/// beyond the actuator limit, motion without the time scale, ...).
Case load_case(const std::filesystem::path& file);

} // namespace cartwheel
