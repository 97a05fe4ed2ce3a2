#pragma once
// Fuzz targets, one per reader of the toolkit's input files. Each takes arbitrary bytes as
// the content of the file it reads and passes when the reader either succeeds or throws
// libsim::InputError; any other exception aborts with its message, and a crash, a leak or
// undefined behaviour is caught by the sanitizers of the build. The same functions serve
// the deterministic driver that ctest runs (fuzz_driver.cpp, any compiler) and, with
// -DPLANING_FUZZ_LIBFUZZER=ON under Clang, one libFuzzer program per target.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace planing::fuzz {

struct Target {
  const char* name;
  void (*run)(const std::uint8_t* data, std::size_t size);
  /// Separator the target splits its input at (several files in one input), or nullptr.
  const char* separator;
};

/// campaign (campaign.yaml, and runs.csv after a "\n----\n" line), run_csv, vessel,
/// manoeuvre, test_matrix, trial (summary, CSV track and MARIN track from the same bytes).
const std::vector<Target>& Targets();
const Target* FindTarget(const std::string& name);

}  // namespace planing::fuzz
