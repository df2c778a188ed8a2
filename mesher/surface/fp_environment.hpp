#pragma once
/// \file
/// Internal to mesher/surface (not part of its interface): a scoped floating-point
/// environment for calls into CGAL and Embree.
///
/// CGAL's interval filters and Embree's traversal compute with infinities and NaNs on purpose
/// (reciprocals of zero ray-direction components, empty boxes); with the test suite's traps
/// enabled (FE_INVALID, FE_DIVBYZERO, FE_OVERFLOW) that would kill the process inside the
/// library (observed: Embree's BVH build, in its TBB tasks, stops the unit tests with SIGFPE
/// when the traps are left on; CGAL's calls here have not trapped so far, but its filters are
/// allowed to). TBB propagates the FP settings of the thread that starts a parallel
/// algorithm to its tasks, so masking on the calling thread covers Embree's build. Embree
/// also asks for flush-to-zero and denormals-are-zero in MXCSR on every thread
/// that traces rays (performance; results do not depend on it). CGAL must NOT run with
/// FTZ/DAZ: its interval filters rely on correctly rounded (gradual-underflow) arithmetic, and
/// a tiny bound flushed to zero could certify a wrong sign. The guard masks every trap,
/// optionally sets FTZ/DAZ, and on exit restores the caller's MXCSR and trap mask and clears
/// the flags raised inside, so the caller's own arithmetic is still checked.

#include <cfenv>

#if defined(__SSE__) || defined(__x86_64__)
#include <xmmintrin.h>
#define CARTWHEEL_HAVE_MXCSR 1
#endif

namespace cartwheel::surface_detail {

/// Whether the guard sets flush-to-zero / denormals-are-zero (Embree) or not (CGAL).
enum class Denormals { keep, flush_to_zero };

class ScopedLibraryFpEnv {
  public:
    explicit ScopedLibraryFpEnv(Denormals denormals) : m_traps(fegetexcept()) {
#ifdef CARTWHEEL_HAVE_MXCSR
        m_mxcsr = _mm_getcsr();
#endif
        fedisableexcept(FE_ALL_EXCEPT);
#ifdef CARTWHEEL_HAVE_MXCSR
        // 0x8040: FTZ (bit 15) and DAZ (bit 6).
        if (denormals == Denormals::flush_to_zero) _mm_setcsr(_mm_getcsr() | 0x8040U);
#else
        (void)denormals;
#endif
    }
    ~ScopedLibraryFpEnv() {
        feclearexcept(FE_ALL_EXCEPT);
#ifdef CARTWHEEL_HAVE_MXCSR
        // Restores FTZ/DAZ and the SSE masks, with the sticky flags cleared.
        _mm_setcsr(m_mxcsr & ~0x3FU);
#endif
        feenableexcept(m_traps);
    }
    ScopedLibraryFpEnv(const ScopedLibraryFpEnv&) = delete;
    ScopedLibraryFpEnv& operator=(const ScopedLibraryFpEnv&) = delete;

  private:
    int m_traps;
#ifdef CARTWHEEL_HAVE_MXCSR
    unsigned int m_mxcsr = 0;
#endif
};

} // namespace cartwheel::surface_detail
