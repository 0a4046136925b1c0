# GMP and MPFR (C libraries without CMake packages) as the imported targets
# olc::gmp and olc::mpfr. Included by the build and, installed, by
# olcConfig.cmake; sets olc_multiprecision_FOUND.
set(olc_multiprecision_FOUND TRUE)
foreach(lib gmp mpfr)
  string(TOUPPER ${lib} LIB)
  if(NOT TARGET olc::${lib})
    find_library(${LIB}_LIBRARY ${lib})
    find_path(${LIB}_INCLUDE_DIR ${lib}.h)
    if(NOT ${LIB}_LIBRARY OR NOT ${LIB}_INCLUDE_DIR)
      set(olc_multiprecision_FOUND FALSE)
      continue()
    endif()
    add_library(olc::${lib} UNKNOWN IMPORTED)
    set_target_properties(olc::${lib} PROPERTIES IMPORTED_LOCATION "${${LIB}_LIBRARY}"
                                                 INTERFACE_INCLUDE_DIRECTORIES "${${LIB}_INCLUDE_DIR}")
  endif()
endforeach()
# MPFR is built on GMP: link order mpfr, then gmp.
if(TARGET olc::mpfr AND TARGET olc::gmp)
  set_target_properties(olc::mpfr PROPERTIES INTERFACE_LINK_LIBRARIES olc::gmp)
endif()
