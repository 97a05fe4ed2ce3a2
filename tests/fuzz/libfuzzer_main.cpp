// The libFuzzer entry point of one target (PLANING_FUZZ_TARGET names it): built only with
// -DPLANING_FUZZ_LIBFUZZER=ON under Clang, e.g.
//   fuzz_vessel -max_total_time=600 tests/fuzz/corpus_vessel ../vessels
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "fuzz_targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const planing::fuzz::Target* target = planing::fuzz::FindTarget(PLANING_FUZZ_TARGET);
  if (target == nullptr) std::abort();
  target->run(data, size);
  return 0;
}
