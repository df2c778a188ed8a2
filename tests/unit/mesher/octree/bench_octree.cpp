// Octree build of RM-1 (the `missile` recipe, the quickstart case's domain and regions, levels
// lowered by `shift` to set the size): leaves per second and bytes per leaf. Writes
// build/benchmarks/bench_octree.csv (benchmark,case,metric,value,unit,threads,cells).
#include "common/log/log.hpp"
#include "common/shapes/missile.hpp"
#include "mesher/octree/refine.hpp"

#include <chrono>
#include <filesystem>
#include <fstream>

#include <benchmark/benchmark.h>
#include <tbb/global_control.h>
#include <tbb/info.h>

using namespace cartwheel;

namespace {

RefineRegion axis_region(RefineRegion::Kind kind, Vec3 start, Vec3 end, double r0, double r1,
                         double inner, int level) {
    RefineRegion r;
    r.kind = kind;
    r.start = start;
    r.end = end;
    r.radius_start = r0;
    r.radius_end = r1;
    r.inner_radius = inner;
    r.level = level;
    return r;
}

/// The quickstart case (cases/quickstart/case.toml) with every level lowered by `shift`.
RefineRequest<3> quickstart_request(const Triangulation& s, int shift) {
    RefineRequest<3> request;
    request.facet_max_level.resize(s.facet_count());
    for (std::size_t f = 0; f < s.facet_count(); ++f) {
        const std::string& name = s.components[static_cast<std::size_t>(s.facet_component[f])].name;
        request.facet_max_level[f] = (name.starts_with("canard") ? 12 : 10) - shift;
    }
    // cone: cell size 0.5 of root 32 -> level 6; shell: 0.125 -> level 8.
    request.regions.push_back(region_request<3>(axis_region(
        RefineRegion::Kind::cone, Vec3(-1, 0, 0), Vec3(21, 0, 0), 1.5, 16.0, 0.0, 6 - shift)));
    request.regions.push_back(region_request<3>(axis_region(
        RefineRegion::Kind::shell, Vec3(2.5, 0, 0), Vec3(22, 0, 0), 1.6, 1.6, 0.5, 8 - shift)));
    return request;
}

void write_csv(const std::string& name, double leaves_per_s, double bytes_per_leaf,
               double octree_bytes_per_leaf, std::size_t leaves) {
    const std::filesystem::path dir = std::filesystem::path(CARTWHEEL_BINARY_DIR) / "benchmarks";
    std::filesystem::create_directories(dir);
    std::ofstream out(dir / "bench_octree.csv", std::ios::app);
    const int threads = static_cast<int>(
        tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism));
    out << "bench_octree," << name << ",leaves_per_second," << leaves_per_s << ",1/s," << threads
        << ',' << leaves << '\n'
        << "bench_octree," << name << ",peak_bytes_per_leaf," << bytes_per_leaf << ",B," << threads
        << ',' << leaves << '\n'
        << "bench_octree," << name << ",octree_bytes_per_leaf," << octree_bytes_per_leaf << ",B,"
        << threads << ',' << leaves << '\n';
}

void BM_OctreeRm1(benchmark::State& state) {
    const int shift = static_cast<int>(state.range(0));
    const Triangulation surface = make_missile(rm1_missile());
    const Grid<3> grid(Vec3(-22, -16, -16), Vec3(42, 16, 16), {2, 1, 1});
    const RefineRequest<3> request = quickstart_request(surface, shift);
    std::size_t leaves = 0, bytes = 0;
    double seconds = 0.0;
    for (auto _ : state) {
        const auto start = std::chrono::steady_clock::now();
        RefinedOctree<3> octree = build_octree(grid, surface, request);
        seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        leaves = octree.tree.size();
        bytes = octree.memory_bytes();
        benchmark::DoNotOptimize(octree);
    }
    const double per_s =
        static_cast<double>(leaves) * static_cast<double>(state.iterations()) / seconds;
    const double peak = static_cast<double>(peak_memory_bytes()) / static_cast<double>(leaves);
    state.counters["leaves"] = static_cast<double>(leaves);
    state.counters["leaves_per_s"] = per_s;
    state.counters["peak_B_per_leaf"] = peak;
    state.counters["octree_B_per_leaf"] = static_cast<double>(bytes) / static_cast<double>(leaves);
    write_csv("rm1-quickstart-minus-" + std::to_string(shift), per_s, peak,
              static_cast<double>(bytes) / static_cast<double>(leaves), leaves);
}

} // namespace

// shift 1: 0.4M leaves; 0: the quickstart case's own levels (1.3M); -1: one level deeper (the
// 3.4M-cell scale of the mesher's target).
BENCHMARK(BM_OctreeRm1)->Arg(1)->Arg(0)->Arg(-1)->Unit(benchmark::kSecond)->Iterations(1);

BENCHMARK_MAIN();
