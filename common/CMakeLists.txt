# The library every stage links. One target; each module folder lists its own sources in
# sources.cmake so the folders stay independent.
add_library(cartwheel_common)
add_library(cartwheel::common ALIAS cartwheel_common)
target_include_directories(cartwheel_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(cartwheel_common
  PUBLIC Eigen3::Eigen tomlplusplus::tomlplusplus spdlog::spdlog fmt::fmt TBB::tbb
  PRIVATE CGAL::CGAL ZLIB::ZLIB ${VTK_LIBRARIES} Threads::Threads)
cartwheel_target_defaults(cartwheel_common)

include(config/sources.cmake)
include(log/sources.cmake)
include(io/sources.cmake)
include(geometry/sources.cmake)
include(shapes/sources.cmake)
include(casefile/sources.cmake)
include(motion/sources.cmake)
