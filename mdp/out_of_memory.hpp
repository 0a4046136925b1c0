// Running out of memory as an exception a tool can report, not an abort.
#pragma once

#include <cstdint>

namespace olc {

// Makes GMP (and MPFR, which allocates through it) throw std::bad_alloc when
// memory runs out, instead of printing and aborting; call once in main.
void throw_bad_alloc_from_gmp();

// The memory a tool's process may use (--max-memory), in bytes: past it an
// allocation fails, and the tool reports "out of memory" with the stage and
// exit 2 instead of the machine swapping or the kernel killing it. Set once
// in main as the soft address-space limit; 0 means none. Not applied under
// AddressSanitizer, whose shadow memory is address space too. Returns
// whether the limit is in force.
inline constexpr std::uint64_t default_process_memory = std::uint64_t{4} << 30;
bool limit_process_memory(std::uint64_t bytes);

}  // namespace olc
