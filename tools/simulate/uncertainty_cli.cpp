#include "uncertainty_cli.hpp"

#include <unistd.h>

#include <charconv>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/options.hpp"
#include "libsim/core/errors.hpp"
#include "libsim/formats/table_io.hpp"
#include "libsim/uncertainty/propagation.hpp"

namespace po = boost::program_options;

namespace planing_simulate {
namespace {

// FNV-1a, 64 bits, of a file's bytes: names the content of an input in a study's identity.
std::string ContentHash(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw libsim::InputError(path + ": cannot open");
  std::uint64_t h = 0xcbf29ce484222325ULL;
  char buffer[1 << 16];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    for (std::streamsize i = 0; i < in.gcount(); ++i) {
      h ^= static_cast<unsigned char>(buffer[i]);
      h *= 0x100000001b3ULL;
    }
  }
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h));
  return text;
}

double ParseNumber(const std::string& text, const std::string& what) {
  double v = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size() || text.empty()) {
    throw libsim::InputError(what + ": expected a number, got '" + text + "'");
  }
  return v;
}

// The progress bar: redrawn in place on a terminal at most ten times a second; on anything
// else (a log file, --progress) one line per tenth of the work. Nothing before one second,
// so short studies stay quiet.
class ProgressBar {
 public:
  explicit ProgressBar(bool forced) : terminal_(isatty(STDERR_FILENO) == 1), enabled_(forced || terminal_) {}
  void Update(long done, long total, long failed) {
    if (!enabled_) return;
    const double elapsed = Seconds();
    if (elapsed < 1.0 && done < total) return;
    const double left = done > 0 ? elapsed * static_cast<double>(total - done) / static_cast<double>(done) : 0.0;
    if (terminal_) {
      if (done < total && elapsed - last_draw_ < 0.1) return;
      last_draw_ = elapsed;
      constexpr int kWidth = 30;
      const int filled = static_cast<int>(kWidth * done / std::max(1L, total));
      std::string bar(static_cast<std::size_t>(filled), '#');
      bar.resize(kWidth, '.');
      std::fprintf(stderr, "\rplaning-simulate: Monte Carlo [%s] %ld/%ld runs, %ld failed, %.0f s, about %.0f s left ",
                   bar.c_str(), done, total, failed, elapsed, left);
      if (done == total) std::fprintf(stderr, "\n");
    } else {
      const long tenth = 10 * done / std::max(1L, total);
      if (tenth <= last_tenth_ && done < total) return;
      last_tenth_ = tenth;
      std::fprintf(stderr, "planing-simulate: Monte Carlo %ld/%ld runs, %ld failed, %.1f s, about %.0f s left\n", done, total,
                   failed, elapsed, left);
    }
  }

 private:
  double Seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  bool terminal_, enabled_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  double last_draw_ = -1.0;
  long last_tenth_ = -1;
};

}  // namespace

void AddMonteCarloOptions(po::options_description* options, MonteCarloFlags* flags) {
  options->add_options()
      ("monte-carlo", po::value(&flags->samples), "N: Monte Carlo study of N samples of the uncertain parameters; writes "
       "distribution.json, sensitivity.json, samples.csv, uncertainty.md and <run>_band.svg instead of the single run's outputs")
      ("covariance", po::value(&flags->covariance), "fit_summary.json of the fit that wrote the --vessel coefficient file: "
       "its coefficients are sampled jointly from the fit's full covariance")
      ("vary", po::value(&flags->ranges)->composing(), "NAME=LOWER:UPPER (repeatable): a vessel parameter sampled uniformly "
       "from a stated range (estimated terms, e.g. hull.Xudot, damping.kappa_roll)")
      ("seed", po::value(&flags->seed)->default_value(1), "seed of the Monte Carlo samples (same seed, same result)")
      ("threads", po::value(&flags->threads)->default_value(0), "worker threads (0: one per core); the result does not depend on it")
      ("shard", po::value(&flags->shard), "K/N: run shard K (0 .. N-1) of N and write shard.json and tasks.bin for planing-merge")
      ("progress", po::bool_switch(&flags->progress), "progress bar on stderr even when it is not a terminal");
}

bool MonteCarloRequested(const po::variables_map& vm, const MonteCarloFlags& flags, bool sweep) {
  if (!vm.count("monte-carlo")) {
    for (const char* f : {"covariance", "vary", "shard"}) {
      if (vm.count(f)) throw libsim::InputError(std::string("--") + f + ": expected it with --monte-carlo N, got it alone");
    }
    return false;
  }
  if (flags.samples < 2) throw libsim::InputError("--monte-carlo: expected at least 2 samples, got " + std::to_string(flags.samples));
  if (flags.covariance.empty() && flags.ranges.empty()) {
    throw libsim::InputError("--monte-carlo: expected uncertain parameters (--covariance FIT_SUMMARY.json and/or --vary "
                             "NAME=LOWER:UPPER), got none");
  }
  if (sweep) throw libsim::InputError("--sweep: expected either a sweep (flag or manoeuvre file) or --monte-carlo, got both");
  if (flags.threads < 0 || flags.threads > kMaxThreads) {
    throw libsim::InputError("--threads: expected 0 (one per core) to " + std::to_string(kMaxThreads) + ", got " +
                             std::to_string(flags.threads));
  }
  return true;
}

std::size_t RunMonteCarlo(const MonteCarloFlags& flags, const libsim::Vessel& vessel, const std::string& vessel_path,
                   const libsim::ManoeuvreRequest& request, const std::string& output_dir) {
  libsim::UncertaintyStudy study;
  study.vessel = vessel;
  study.request = request;
  study.samples = flags.samples;
  study.seed = flags.seed;
  std::ostringstream identity;
  identity.precision(17);
  identity << "vessel " << ContentHash(vessel_path);
  if (!flags.covariance.empty()) {
    study.parameters.AddFitCovariance(flags.covariance, vessel);
    identity << "; covariance " << ContentHash(flags.covariance);
  }
  for (const std::string& range : flags.ranges) {
    const std::size_t eq = range.find('='), colon = range.find(':', eq == std::string::npos ? 0 : eq);
    if (eq == std::string::npos || eq == 0 || colon == std::string::npos) {
      throw libsim::InputError("--vary: expected NAME=LOWER:UPPER, got '" + range + "'");
    }
    const std::string name = range.substr(0, eq);
    study.parameters.AddUniformRange(name, ParseNumber(range.substr(eq + 1, colon - eq - 1), "--vary " + name + " lower bound"),
                                     ParseNumber(range.substr(colon + 1), "--vary " + name + " upper bound"), vessel);
    identity << "; vary " << range;
  }
  identity << "; manoeuvre " << request.kind << " speed " << request.speed << " rudder " << request.rudder << " heading "
           << request.heading << " side " << request.side << " disturbance " << request.disturb_v << " " << request.disturb_r
           << " " << request.disturb_phi << " " << request.disturb_theta << " method "
           << (request.options.method == libsim::SimulationOptions::Method::kAdaptive ? "adaptive" : "rk4") << " scale "
           << (request.full_scale ? request.full_scale->scale() : 1.0) << " density ratio "
           << (request.full_scale ? request.full_scale->density_ratio() : 1.0);
  study.identity = identity.str();

  libsim::StudyRunOptions options;
  options.threads = flags.threads;
  if (!flags.shard.empty()) options.shard = libsim::ParseShard(flags.shard, "--shard");
  ProgressBar bar(flags.progress);
  options.progress = [&bar](long done, long total, long failed) { bar.Update(done, total, failed); };
  planing::tools::Progress("planing-simulate: Monte Carlo study of %s, %ld samples of %zu uncertain parameters%s",
                           request.kind.c_str(), flags.samples, study.parameters.size(),
                           flags.shard.empty() ? "" : (", shard " + flags.shard).c_str());
  libsim::KeepFreedMemoryForReuse();
  const libsim::StudyResults results = libsim::RunUncertaintyStudy(study, options);
  const auto files = flags.shard.empty() ? libsim::StudyReportFiles(results) : libsim::ShardFiles(results);
  std::filesystem::create_directories(output_dir);
  for (const auto& f : files) libsim::WriteFileAtomically((std::filesystem::path(output_dir) / f.name).string(), f.content);
  return files.size();
}

}  // namespace planing_simulate
