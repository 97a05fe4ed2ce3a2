// Deterministic fuzzing of one target (fuzz_targets.hpp) for ctest, with any compiler: every
// seed file is run as it is, then `--iterations` inputs made from the seeds by mutations
// drawn from a generator with a fixed seed (flipped and replaced bytes, inserted and deleted
// runs, numbers swapped for extreme ones, tokens of the seeds spliced in, duplicated and
// truncated spans). The same arguments give the same inputs. The run stops early, and says
// so, when --max-seconds have passed, so that a slow (sanitizer) build stays within the suite's
// time; an input that takes longer than --max-input-seconds is reported as a hang.
//
//   fuzz_driver TARGET [--iterations N] [--seed S] [--max-seconds T] [--max-input-seconds H] SEED_FILE...

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "fuzz_targets.hpp"

namespace {

using Bytes = std::string;

// Values that readers must refuse or handle at the edges: beyond a double's range, special
// values, signs, huge counts, control and non-ASCII bytes.
const std::vector<std::string> kInterestingTokens = {
    "1e999", "-1e999", "4.9e-325", "1e-400", "nan", "-nan", "inf", "-inf", ".inf", ".nan", "-0", "+0", "0",
    "1e308", "2147483648", "-2147483649", "18446744073709551616", "9999999999", "1e9", "-1", "+-1", "0x10",
    "\"", "'", ",", ":", ": ", "- ", "[", "]", "{", "}", "&a", "*a", "!!str", "#", "\r\n", "\t", "\xEF\xBB\xBF",
    "\x1b[31m", "\x07", std::string(1, '\0'), "\xff\xfe", "~", "null", "true", "..", "../", "/", "runs/../../x"};

struct Options {
  std::string target;
  long iterations = 2000;
  unsigned long long seed = 1;
  double max_seconds = 5.0;
  double max_input_seconds = 10.0;
  std::vector<std::string> seed_files;
};

Bytes ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream content;
  content << in.rdbuf();
  return content.str();
}

std::vector<std::string> Tokens(const std::vector<Bytes>& seeds) {
  std::vector<std::string> tokens = kInterestingTokens;
  for (const auto& seed : seeds) {
    std::string word;
    for (const char c : seed) {
      const bool part = std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '-';
      if (part) {
        word += c;
      } else {
        if (word.size() > 1 && word.size() < 40) tokens.push_back(word);
        word.clear();
      }
    }
  }
  std::sort(tokens.begin(), tokens.end());
  tokens.erase(std::unique(tokens.begin(), tokens.end()), tokens.end());
  return tokens;
}

class Mutator {
 public:
  Mutator(unsigned long long seed, std::vector<Bytes> seeds)
      : rng_(seed), seeds_(std::move(seeds)), tokens_(Tokens(seeds_)) {}

  Bytes Next() {
    Bytes input = seeds_[Pick(seeds_.size())];
    const std::size_t mutations = 1 + Pick(4);
    for (std::size_t m = 0; m < mutations; ++m) Mutate(input);
    constexpr std::size_t kMaxInput = 1 << 16;
    if (input.size() > kMaxInput) input.resize(kMaxInput);
    return input;
  }

 private:
  std::size_t Pick(std::size_t n) { return n == 0 ? 0 : static_cast<std::size_t>(rng_() % n); }

  // The start of a number in the input, or npos.
  std::size_t NumberAt(const Bytes& s, std::size_t from) {
    for (std::size_t i = from; i < s.size(); ++i) {
      if (std::isdigit(static_cast<unsigned char>(s[i]))) {
        std::size_t start = i;
        while (start > 0 && (std::isdigit(static_cast<unsigned char>(s[start - 1])) || s[start - 1] == '.' ||
                             s[start - 1] == '-' || s[start - 1] == 'e')) {
          --start;
        }
        return start;
      }
    }
    return Bytes::npos;
  }

  void Mutate(Bytes& s) {
    const std::size_t at = Pick(s.size() + 1);
    switch (Pick(9)) {
      case 0:  // flip one bit
        if (!s.empty()) s[Pick(s.size())] ^= static_cast<char>(1u << Pick(8));
        break;
      case 1:  // replace a byte by any byte
        if (!s.empty()) s[Pick(s.size())] = static_cast<char>(Pick(256));
        break;
      case 2:  // delete a run
        if (!s.empty()) s.erase(Pick(s.size()), 1 + Pick(16));
        break;
      case 3:  // insert a token
        s.insert(at, tokens_[Pick(tokens_.size())]);
        break;
      case 4: {  // replace a number by an extreme one
        const std::size_t start = NumberAt(s, Pick(s.size() + 1));
        if (start == Bytes::npos) break;
        std::size_t end = start;
        while (end < s.size() && (std::isalnum(static_cast<unsigned char>(s[end])) || s[end] == '.' || s[end] == '-' ||
                                  s[end] == '+')) {
          ++end;
        }
        s.replace(start, end - start, kInterestingTokens[Pick(20)]);
        break;
      }
      case 5: {  // duplicate a span (lists that grow, keys given twice)
        if (s.empty()) break;
        const std::size_t begin = Pick(s.size()), length = 1 + Pick(std::min<std::size_t>(256, s.size() - begin));
        s.insert(Pick(s.size() + 1), s.substr(begin, length));
        break;
      }
      case 6:  // truncate
        s.resize(Pick(s.size() + 1));
        break;
      case 7: {  // splice a span of another seed
        const Bytes& other = seeds_[Pick(seeds_.size())];
        if (other.empty()) break;
        const std::size_t begin = Pick(other.size()), length = 1 + Pick(std::min<std::size_t>(128, other.size() - begin));
        s.insert(at, other.substr(begin, length));
        break;
      }
      default: {  // swap a line with another
        std::vector<std::string> lines;
        std::size_t start = 0;
        for (std::size_t i = 0; i <= s.size(); ++i) {
          if (i == s.size() || s[i] == '\n') {
            lines.push_back(s.substr(start, i - start));
            start = i + 1;
          }
        }
        if (lines.size() < 2) break;
        std::swap(lines[Pick(lines.size())], lines[Pick(lines.size())]);
        s.clear();
        for (std::size_t i = 0; i < lines.size(); ++i) s += (i ? "\n" : "") + lines[i];
        break;
      }
    }
  }

  std::mt19937_64 rng_;
  std::vector<Bytes> seeds_;
  std::vector<std::string> tokens_;
};

int Usage() {
  std::fprintf(stderr,
               "usage: fuzz_driver TARGET [--iterations N] [--seed S] [--max-seconds T] [--max-input-seconds H] "
               "SEED_FILE...\ntargets:");
  for (const auto& t : planing::fuzz::Targets()) std::fprintf(stderr, " %s", t.name);
  std::fprintf(stderr, "\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (argc < 3) return Usage();
  o.target = argv[1];
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string { return i + 1 < argc ? argv[++i] : ""; };
    if (a == "--iterations") o.iterations = std::atol(value().c_str());
    else if (a == "--seed") o.seed = std::strtoull(value().c_str(), nullptr, 10);
    else if (a == "--max-seconds") o.max_seconds = std::atof(value().c_str());
    else if (a == "--max-input-seconds") o.max_input_seconds = std::atof(value().c_str());
    else o.seed_files.push_back(a);
  }
  const planing::fuzz::Target* target = planing::fuzz::FindTarget(o.target);
  if (target == nullptr || o.seed_files.empty()) return Usage();
  std::vector<Bytes> seeds;
  for (const auto& f : o.seed_files) seeds.push_back(ReadFile(f));

  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  double slowest = 0.0;
  auto run = [&](const Bytes& input, long index) {
    const auto begin = Clock::now();
    target->run(reinterpret_cast<const std::uint8_t*>(input.data()), input.size());
    const double seconds = std::chrono::duration<double>(Clock::now() - begin).count();
    slowest = std::max(slowest, seconds);
    if (seconds > o.max_input_seconds) {
      std::fprintf(stderr, "fuzz %s: input %ld took %.1f s (more than %.1f s): a hang; its bytes:\n", o.target.c_str(),
                   index, seconds, o.max_input_seconds);
      std::fwrite(input.data(), 1, std::min<std::size_t>(input.size(), 4096), stderr);
      std::exit(1);
    }
  };
  for (std::size_t k = 0; k < seeds.size(); ++k) run(seeds[k], -static_cast<long>(k) - 1);
  Mutator mutator(o.seed, seeds);
  long done = 0;
  for (; done < o.iterations; ++done) {
    if (std::chrono::duration<double>(Clock::now() - start).count() > o.max_seconds) break;
    run(mutator.Next(), done);
  }
  const double total = std::chrono::duration<double>(Clock::now() - start).count();
  std::printf("fuzz %s: %zu seeds and %ld of %ld mutated inputs in %.2f s (slowest %.3f s)%s: every input read or "
              "refused with an InputError\n",
              o.target.c_str(), seeds.size(), done, o.iterations, total, slowest,
              done < o.iterations ? ", stopped by --max-seconds" : "");
  return 0;
}
