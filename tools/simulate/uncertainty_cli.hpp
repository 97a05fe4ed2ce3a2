#pragma once
// planing-simulate's Monte Carlo mode: the flags, and the call into libsim's uncertainty
// engine (libsim/uncertainty/propagation.hpp) with a progress bar on stderr.

#include <boost/program_options.hpp>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "libsim/uncertainty/manoeuvre_set.hpp"
#include "libsim/model/vessel.hpp"

namespace planing_simulate {

struct MonteCarloFlags {
  long samples = 0;
  std::string covariance;            ///< fit_summary.json
  std::vector<std::string> ranges;   ///< NAME=LOWER:UPPER
  std::uint64_t seed = 1;
  int threads = 0;
  std::string shard;                 ///< K/N, empty for the whole study
  bool progress = false;
};

/// Adds --monte-carlo, --covariance, --vary, --seed, --threads, --shard and --progress.
void AddMonteCarloOptions(boost::program_options::options_description* options, MonteCarloFlags* flags);

/// True when the command line asks for a Monte Carlo study; throws libsim::InputError for
/// study flags without --monte-carlo, --monte-carlo without uncertain parameters or with a
/// sweep (`sweep`: from the flag or the manoeuvre file), or a thread count out of range.
bool MonteCarloRequested(const boost::program_options::variables_map& vm, const MonteCarloFlags& flags, bool sweep);

/// Most worker threads --threads accepts (far more than any node has cores).
inline constexpr int kMaxThreads = 1024;

/// Runs the study on `vessel` (loaded from `vessel_path`) and writes its outputs into
/// `output_dir`: the report (distribution.json, sensitivity.json, samples.csv,
/// uncertainty.md, <run>_band.svg), or with --shard the shard's shard.json and tasks.bin.
/// Returns how many files it wrote.
std::size_t RunMonteCarlo(const MonteCarloFlags& flags, const libsim::Vessel& vessel, const std::string& vessel_path,
                   const libsim::ManoeuvreRequest& request, const std::string& output_dir);

}  // namespace planing_simulate
