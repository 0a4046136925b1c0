// Running out of memory as an exception a tool can report, not an abort.
#pragma once

namespace olc {

// Makes GMP (and MPFR, which allocates through it) throw std::bad_alloc when
// memory runs out, instead of printing and aborting; call once in main.
void throw_bad_alloc_from_gmp();

}  // namespace olc
