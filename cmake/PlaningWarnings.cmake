# Warnings and sanitizers for the project's own targets only; dependencies are left alone.
#
# -Wrestrict is switched off for GCC before 13: at -O3 (Release) GCC 12 warns that inlined
# std::string appends (operator+, append of a literal) "may overlap", with offsets that no
# string can have. It is a false positive of the middle end's range analysis, GCC bug 105651
# ("-Wrestrict false positive with std::string operator+ / append", fixed in GCC 13); under
# PLANING_WERROR=ON it would fail the Release build.
#
# Under PLANING_SANITIZE, Eigen is told that malloc already returns 16-byte aligned memory
# (EIGEN_MALLOC_ALREADY_ALIGNED=1, true of glibc on x86-64). Eigen's Memory.h turns that
# assumption off when it sees __SANITIZE_ADDRESS__ and then uses its "handmade" aligned
# allocator (malloc plus an offset stored before the block), while the prebuilt Ceres,
# compiled without the sanitizer, uses plain malloc and free. A matrix allocated on one side
# and freed on the other (Ceres's covariance hands Eigen objects across) goes through
# mismatched functions, which AddressSanitizer reports as a "bad-free". With the definition
# both sides use plain malloc and free, as in a normal build.
function(planing_configure_target target)
  target_compile_options(${target} PRIVATE
    $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                   -Wno-sign-conversion -Wnon-virtual-dtor>
    $<$<AND:$<CXX_COMPILER_ID:GNU>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,13>>:-Wno-restrict>
    $<$<BOOL:${PLANING_WERROR}>:-Werror>)
  if(PLANING_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer
                                             -fno-sanitize-recover=undefined)
    target_compile_definitions(${target} PRIVATE EIGEN_MALLOC_ALREADY_ALIGNED=1)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
  # A libFuzzer build (Clang) instruments every target for coverage, so that the fuzzer sees
  # the readers' branches and not only its own harness, and under AddressSanitizer and
  # UndefinedBehaviorSanitizer unless PLANING_SANITIZE already adds them.
  if(PLANING_FUZZ_LIBFUZZER)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link)
    if(NOT PLANING_SANITIZE)
      target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer)
      target_compile_definitions(${target} PRIVATE EIGEN_MALLOC_ALREADY_ALIGNED=1)
      target_link_options(${target} PRIVATE -fsanitize=address,undefined)
    endif()
  endif()
endfunction()
