#include "flapsim/integrate/schemes.hpp"

namespace flapsim::integrate {

std::string to_string(Scheme s) {
  switch (s) {
    case Scheme::kModifiedEuler: return "modified-euler";
    case Scheme::kRk4: return "rk4";
    case Scheme::kDormandPrince: return "dopri5";
    case Scheme::kExtrapolatedRk4: return "extrapolated-rk4";
  }
  return "?";
}

}  // namespace flapsim::integrate
