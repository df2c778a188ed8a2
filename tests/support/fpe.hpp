#pragma once
// Scoped suspension of floating-point traps, for third-party code (CGAL's interval filters)
// that computes with infinities on purpose.
#include <cfenv>

namespace cartwheel::test {

class FpeTrapsOff {
  public:
    FpeTrapsOff() : m_saved(fegetexcept()) { fedisableexcept(FE_ALL_EXCEPT); }
    ~FpeTrapsOff() {
        feclearexcept(FE_ALL_EXCEPT);
        feenableexcept(m_saved);
    }
    FpeTrapsOff(const FpeTrapsOff&) = delete;
    FpeTrapsOff& operator=(const FpeTrapsOff&) = delete;

  private:
    int m_saved;
};

} // namespace cartwheel::test
