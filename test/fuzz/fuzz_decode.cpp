// fuzz_decode: seeded mutation fuzzing of the message decoding path of every receiver
// (decode_target.hpp), for a bounded time or number of inputs. The inputs are the seeds (valid
// messages of every type, make_seeds()) mutated: bits flipped, bytes and doubles overwritten,
// truncated, extended, two inputs spliced, the int32 counts (array counts, string lengths)
// overwritten with huge, zero, negative and off-by-one values, the fingerprint with another
// type's, and fresh sequence numbers. An input whose receivers say something new (a verdict or
// an error not seen before, numbers left out) is kept and mutated further.
//
// The sequence of inputs depends on --seed alone: a failure is reproduced by the same --seed and
// --inputs set to the number printed. Fails (exit 1) when a property of decode_target.hpp breaks
// (the input is printed and written to --failure-file), or when a message type never had a message
// pass validation or never one fail it (the fuzzing did not reach it).

#include <algorithm>
#include <chrono>
#include <cinttypes>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <fstream>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "common/cli/cli.hpp"
#include "decode_target.hpp"

namespace {

using concord::fuzz::Seed;
using Bytes = std::vector<std::uint8_t>;

void put_big_endian(Bytes& bytes, std::size_t at, std::uint64_t value, std::size_t n) {
  for (std::size_t i = 0; i < n && at + i < bytes.size(); ++i)
    bytes[at + i] = static_cast<std::uint8_t>(value >> (8 * (n - 1 - i)));
}

std::uint32_t get_int32(const Bytes& bytes, std::size_t at) {
  std::uint32_t v = 0;
  for (std::size_t i = 0; i < 4; ++i) v = (v << 8) | bytes[at + i];
  return v;
}

template <class T>
std::uint64_t bits(T value) {
  if constexpr (sizeof(T) == 8) {
    std::uint64_t b;
    static_assert(sizeof(b) == sizeof(value));
    std::memcpy(&b, &value, sizeof(b));
    return b;
  } else {
    return static_cast<std::uint32_t>(value);
  }
}

// Counts that break a decoder if anything does: negative, zero, and huge ones that overflow
// lcm-gen's bounds check (sizeof(T) * count in an int) or ask for gigabytes. (None between 65536
// and the decode guard's allocation cap: each would cost an allocation of megabytes, and the
// fuzzing would spend its time clearing memory.)
const std::int32_t kCounts[] = {std::numeric_limits<std::int32_t>::min(),
                                std::numeric_limits<std::int32_t>::min() + 1,
                                -2,
                                -1,
                                0,
                                255,
                                256,
                                65536,
                                0x10000000,  // 2^31 / 8: sizeof(double) * count overflows
                                0x20000000,  // 2^31 / 4: for the int32 arrays
                                0x40000000,
                                std::numeric_limits<std::int32_t>::max()};

const double kDoubles[] = {std::numeric_limits<double>::quiet_NaN(),
                           -std::numeric_limits<double>::quiet_NaN(),
                           std::numeric_limits<double>::signaling_NaN(),
                           std::numeric_limits<double>::infinity(),
                           -std::numeric_limits<double>::infinity(),
                           std::numeric_limits<double>::max(),
                           std::numeric_limits<double>::denorm_min(),
                           -0.0,
                           -1.0,
                           1e300};

const std::uint8_t kBytes[] = {0x00, 0x01, 0x7f, 0x80, 0xff, 0xfe};

class Mutator {
 public:
  Mutator(std::uint64_t seed, const std::vector<Seed>& seeds, std::size_t max_length)
      : rng_(seed), seeds_(seeds), max_length_(max_length) {}

  /// The next input: a seed or a kept input, mutated.
  Bytes next() {
    Bytes x;
    int mutations = 1 + static_cast<int>(below(3));
    if (kept_.empty() || below(2) == 0) {
      const Seed& s = seeds_[below(seeds_.size())];
      x = s.bytes;
      if (below(2) == 0) put_big_endian(x, s.seq_offset, next_seq_++, 8);  // a fresh seq
      if (!s.counts.empty() && below(3) == 0) {
        for (std::size_t n = 1 + below(2); n > 0; --n) overwrite_count(x, s);
        mutations = static_cast<int>(below(3));  // maybe nothing else: the count alone
      }
    } else {
      x = kept_[below(kept_.size())];
    }
    for (int i = 0; i < mutations; ++i) mutate(x);
    if (x.size() > max_length_) x.resize(max_length_);
    return x;
  }

  /// Keeps x to mutate further (at most kMaxKept inputs: then one replaces a random one).
  void keep(const Bytes& x) {
    if (kept_.size() < kMaxKept) {
      kept_.push_back(x);
    } else {
      kept_[below(kept_.size())] = x;
    }
  }
  const std::vector<Bytes>& kept() const { return kept_; }

 private:
  static constexpr std::size_t kMaxKept = 4096;

  std::uint64_t below(std::uint64_t n) { return rng_() % n; }

  void overwrite_count(Bytes& x, const Seed& s) {
    const std::size_t at = s.counts[below(s.counts.size())];
    const std::uint32_t was = get_int32(x, at);
    std::uint32_t value;
    switch (below(4)) {
      case 0:
        value = was + 1;  // one past the data
        break;
      case 1:
        value = was - 1;
        break;
      case 2:  // another count of the same message
        value = get_int32(x, s.counts[below(s.counts.size())]);
        break;
      default:
        value = static_cast<std::uint32_t>(kCounts[below(std::size(kCounts))]);
    }
    put_big_endian(x, at, value, 4);
  }

  void mutate(Bytes& x) {
    switch (below(9)) {
      case 0: {  // flip 1 to 8 bits
        if (x.empty()) break;
        for (std::size_t n = 1 + below(8); n > 0; --n)
          x[below(x.size())] ^= static_cast<std::uint8_t>(1u << below(8));
        break;
      }
      case 1: {  // overwrite 1 to 4 bytes
        if (x.empty()) break;
        for (std::size_t n = 1 + below(4); n > 0; --n)
          x[below(x.size())] =
              below(2) ? kBytes[below(std::size(kBytes))] : static_cast<std::uint8_t>(rng_());
        break;
      }
      case 2: {  // a double: NaN, infinite, huge, tiny, negative
        if (x.size() < 8) break;
        put_big_endian(x, below(x.size() - 7), bits(kDoubles[below(std::size(kDoubles))]), 8);
        break;
      }
      case 3: {  // an int32 anywhere: a count where the layout moved
        if (x.size() < 4) break;
        put_big_endian(x, below(x.size() - 3), bits(kCounts[below(std::size(kCounts))]), 4);
        break;
      }
      case 4:  // truncate
        x.resize(below(x.size() + 1));
        break;
      case 5: {  // extend: random bytes, or a copy of the input's own tail
        const std::size_t n = 1 + below(64);
        if (below(2) == 0 || x.empty()) {
          for (std::size_t i = 0; i < n; ++i) x.push_back(static_cast<std::uint8_t>(rng_()));
        } else {
          const std::size_t from = below(x.size());
          const Bytes tail(x.begin() + static_cast<std::ptrdiff_t>(from), x.end());
          x.insert(x.end(), tail.begin(), tail.end());
        }
        break;
      }
      case 6: {  // splice: a prefix of this one, a suffix of another (maybe of another type)
        const Bytes& other = kept_.empty() || below(2) ? seeds_[below(seeds_.size())].bytes
                                                       : kept_[below(kept_.size())];
        const std::size_t cut = below(x.size() + 1);
        const std::size_t from = below(other.size() + 1);
        x.resize(cut);
        x.insert(x.end(), other.begin() + static_cast<std::ptrdiff_t>(from), other.end());
        break;
      }
      case 7: {  // another type's fingerprint
        const Bytes& other = seeds_[below(seeds_.size())].bytes;
        for (std::size_t i = 0; i < 8 && i < x.size(); ++i) x[i] = other[i];
        break;
      }
      default: {  // duplicate or drop a block (shifts what follows)
        if (x.size() < 2) break;
        const std::size_t at = below(x.size());
        const std::size_t n = std::min<std::size_t>(1 + below(32), x.size() - at);
        if (below(2) == 0) {
          x.erase(x.begin() + static_cast<std::ptrdiff_t>(at),
                  x.begin() + static_cast<std::ptrdiff_t>(at + n));
        } else {
          const Bytes block(x.begin() + static_cast<std::ptrdiff_t>(at),
                            x.begin() + static_cast<std::ptrdiff_t>(at + n));
          x.insert(x.begin() + static_cast<std::ptrdiff_t>(at), block.begin(), block.end());
        }
      }
    }
  }

  std::mt19937_64 rng_;
  const std::vector<Seed>& seeds_;
  std::size_t max_length_;
  std::vector<Bytes> kept_;
  std::uint64_t next_seq_ = 2;  // the seeds have seq 1
};

std::string hex(const Bytes& x, std::size_t limit) {
  static const char* const kDigits = "0123456789abcdef";
  std::string out;
  for (std::size_t i = 0; i < x.size() && i < limit; ++i) {
    out += kDigits[x[i] >> 4];
    out += kDigits[x[i] & 15];
  }
  if (x.size() > limit) out += "...";
  return out;
}

bool write_file(const std::string& path, const Bytes& x) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(x.data()), static_cast<std::streamsize>(x.size()));
  return static_cast<bool>(out);
}

int run(int argc, char** argv) {
  std::int64_t seed = 1;
  std::int64_t max_inputs = 0;
  double seconds = 5.0;
  int max_length = 65536;
  std::string failure_file = "fuzz_decode_failure.bin";
  std::string seeds_dir;
  std::string kept_dir;
  bool verbose = false;
  concord::cli::Parser cli(
      "fuzz_decode", "[options]",
      "Seeded mutation fuzzing of every receiver's decode, validation and stream filter, until "
      "--inputs inputs or --seconds seconds, whichever comes first.");
  cli.option("--seed", seed, "N", "seed of the mutations (default 1)")
      .option("--inputs", max_inputs, "N", "stop after N inputs (default 0: no limit)")
      .option("--seconds", seconds, "S", "stop after S seconds (default 5; 0: no limit)")
      .option("--max-length", max_length, "BYTES", "longest input (default 65536)")
      .option("--failure-file", failure_file, "FILE",
              "where a failing input is written (default fuzz_decode_failure.bin)")
      .option("--write-seeds", seeds_dir, "DIR",
              "write the seeds into DIR (an existing folder, e.g. libFuzzer's corpus) and exit")
      .option("--write-kept", kept_dir, "DIR",
              "at the end, write the kept inputs into DIR (an existing folder), e.g. to measure "
              "their coverage with libFuzzer's -runs=0")
      .flag("--verbose", verbose, "list the receivers and seeds first");
  int exit_code = 0;
  if (!concord::cli::parse_or_exit(cli, argc, argv, exit_code)) return exit_code;
  if (max_inputs == 0 && seconds <= 0) {
    std::fprintf(stderr, "fuzz_decode: give --inputs or --seconds a limit (see --help)\n");
    return 2;
  }

  const std::vector<Seed> seeds = concord::fuzz::make_seeds();
  if (!seeds_dir.empty()) {
    for (std::size_t i = 0; i < seeds.size(); ++i) {
      const std::string path = seeds_dir + "/" + seeds[i].type + "_" + std::to_string(i) + ".bin";
      if (!write_file(path, seeds[i].bytes)) {
        std::fprintf(stderr, "fuzz_decode: cannot write %s\n", path.c_str());
        return 1;
      }
    }
    std::printf("fuzz_decode: %zu seeds written to %s\n", seeds.size(), seeds_dir.c_str());
    return 0;
  }

  concord::fuzz::DecodeTarget target;
  if (verbose) {
    for (const std::string& line : target.describe()) std::printf("receiver  %s\n", line.c_str());
    for (const Seed& s : seeds)
      std::printf("seed      %s (%s): %zu bytes, %zu counts\n", s.type.c_str(), s.what.c_str(),
                  s.bytes.size(), s.counts.size());
  }
  Mutator mutator(static_cast<std::uint64_t>(seed), seeds, static_cast<std::size_t>(max_length));
  std::set<std::string> seen;
  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  std::uint64_t inputs = 0;
  const char* stopped_by = "--inputs";
  // The seeds themselves first, then mutants.
  for (;;) {
    if (max_inputs > 0 && inputs >= static_cast<std::uint64_t>(max_inputs)) break;
    if (seconds > 0 && inputs % 64 == 0 && elapsed() >= seconds) {
      stopped_by = "--seconds";
      break;
    }
    const Bytes x = inputs < seeds.size() ? seeds[inputs].bytes : mutator.next();
    ++inputs;
    const concord::fuzz::Outcome outcome = target.feed(x.data(), x.size(), true);
    if (outcome.failure) {
      std::printf("fuzz_decode: FAILED on input %" PRIu64 " (%zu bytes): %s\n", inputs, x.size(),
                  outcome.failure->c_str());
      std::printf("  input: %s\n", hex(x, 512).c_str());
      if (write_file(failure_file, x)) std::printf("  written to %s\n", failure_file.c_str());
      std::printf("  reproduce: fuzz_decode --seed %" PRId64 " --inputs %" PRIu64 "\n", seed,
                  inputs);
      return 1;
    }
    bool new_feature = false;
    for (const std::string& f : outcome.features) new_feature |= seen.insert(f).second;
    if (new_feature && inputs > seeds.size()) mutator.keep(x);
  }

  if (!kept_dir.empty()) {
    for (std::size_t i = 0; i < mutator.kept().size(); ++i) {
      const std::string path = kept_dir + "/kept_" + std::to_string(i) + ".bin";
      if (!write_file(path, mutator.kept()[i])) {
        std::fprintf(stderr, "fuzz_decode: cannot write %s\n", path.c_str());
        return 1;
      }
    }
  }
  std::printf("fuzz_decode: seed %" PRId64 ", %" PRIu64
              " inputs in %.1f s (stopped by %s), %zu "
              "seeds, %zu kept inputs, %zu distinct outcomes\n",
              seed, inputs, elapsed(), stopped_by, seeds.size(), mutator.kept().size(),
              seen.size());
  // Per type, of the deliveries of inputs with its fingerprint (to all its receivers).
  std::printf("  %-22s %10s %12s %10s %10s   verdicts\n", "type", "its inputs", "undecodable",
              "rejected", "passed");
  std::map<std::string, std::uint64_t> total;
  bool ok = true;
  for (const auto& [type, tally] : target.tallies()) {
    std::string verdicts;
    std::uint64_t addressed = 0;
    for (const auto& [verdict, n] : tally.verdicts) {
      verdicts += " " + verdict + " " + std::to_string(n);
      total[verdict] += n;
      addressed += n;
    }
    std::printf("  %-22s %10" PRIu64 " %12" PRIu64 " %10" PRIu64 " %10" PRIu64 "  %s\n",
                type.c_str(), addressed, tally.undecodable, tally.rejected, tally.validated,
                verdicts.c_str());
    if (tally.undecodable == 0 || tally.rejected == 0 || tally.validated == 0) {
      std::printf("fuzz_decode: FAILED: no %s was %s: the fuzzing did not reach it\n", type.c_str(),
                  tally.undecodable == 0 ? "undecodable"
                  : tally.rejected == 0  ? "decoded and rejected by find_error()"
                                         : "decoded and passed find_error()");
      ok = false;
    }
  }
  std::string verdicts;
  for (const auto& [verdict, n] : total) verdicts += " " + verdict + " " + std::to_string(n);
  std::printf("  all receivers' verdicts:%s\n", verdicts.c_str());
  std::printf(
      "  (passed: decoded and accepted by find_error(), then checked: counts against their "
      "arrays and the receiver's sizes, no NaN or infinity, an encoding that round-trips)\n");
  if (!ok) return 1;
  std::printf("fuzz_decode: no failure\n");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz_decode: %s\n", e.what());
    return 1;
  }
}
