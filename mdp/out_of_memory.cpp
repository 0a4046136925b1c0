#include "mdp/out_of_memory.hpp"

#include <sys/resource.h>

#include <algorithm>

namespace olc {

bool limit_process_memory(std::uint64_t bytes) {
#if defined(__SANITIZE_ADDRESS__)
  constexpr bool sanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
  constexpr bool sanitized = true;
#else
  constexpr bool sanitized = false;
#endif
#else
  constexpr bool sanitized = false;
#endif
  if (sanitized || bytes == 0) return false;
  rlimit limit{};
  if (getrlimit(RLIMIT_AS, &limit) != 0) return false;
  // The soft limit only, never above the hard one.
  limit.rlim_cur = limit.rlim_max == RLIM_INFINITY ? bytes : std::min<rlim_t>(bytes, limit.rlim_max);
  return setrlimit(RLIMIT_AS, &limit) == 0;
}

}  // namespace olc
