#pragma once
/// @file
/// The process's own memory, as the operating system counts it: what a user's `top` or
/// `/usr/bin/time` shows, every allocation and the loaded libraries included.
#include <cstddef>

#include <sys/resource.h>

namespace flapsim {

/// Peak resident set size of this process so far [bytes] (getrusage; Linux reports kB).
inline std::size_t peak_resident_bytes() {
  rusage u{};
  if (getrusage(RUSAGE_SELF, &u) != 0) return 0;
  return static_cast<std::size_t>(u.ru_maxrss) * 1024u;
}

}  // namespace flapsim
