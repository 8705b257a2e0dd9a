// integration_fuzz_publisher: a hostile but fair peer on a live concord bus (docs/faults.md).
//
//   integration_fuzz_publisher --lcm-url URL --duration S [--rate HZ] [--seed N]
//
// Listens to every concord channel and records what it hears; from the first recorded message on
// it publishes, round robin over the channels it heard, RATE messages per second in all (default
// 500), each one of:
//   random bytes (0 to 2 KB), a recorded message truncated, a recorded message with a wrong
//   fingerprint, a recorded message with random bytes written after its run id (a garbled
//   replay), a recorded message replayed as it was (old seq), a recorded message with the next
//   seq of its stream and another run id than the bus's (a valid-looking message of another run:
//   dropped as foreign), and, with the next seq of the stream and the run id heard on it so that
//   the run and stale filters let them through to the validator: a robot state or joint command
//   with a NaN or an Inf where finite values belong, and a robot state whose num_joints is huge or
//   negative.
// It never writes a plausible message of the bus's run with a fresh seq: every message it sends
// must be dropped. So it keeps no stream's seq-0 message as a sample: replayed with the run's id,
// it would be a restarted publisher of the run to the stale filter (accepted, as a restart must
// be), and nothing but the seq tells the two apart.
// Prints how many of each kind it sent, at the end of --duration or on SIGTERM/SIGINT. Exit 0, or
// 2 on bad usage.

#include <lcm/lcm-cpp.hpp>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <map>
#include <random>
#include <string>
#include <vector>

#include <concord/joint_command_t.hpp>
#include <concord/robot_state_t.hpp>

#include "concord/lcm/channels.hpp"

namespace {

using Bytes = std::vector<std::uint8_t>;

struct Stream {
  std::vector<Bytes> recorded;  ///< the first messages heard but seq 0 (at most kKept)
  std::int64_t last_seq = -1;   ///< the newest seq heard
  std::int64_t run_id = 0;      ///< the run id of the last message heard
};

/// The big-endian int64 at data[at..at+8) (the LCM encoding).
std::int64_t read_int64(const std::uint8_t* data, std::size_t at) {
  std::uint64_t v = 0;
  for (std::size_t i = at; i < at + 8; ++i) v = (v << 8) | data[i];
  return static_cast<std::int64_t>(v);
}
void write_int64(Bytes& out, std::size_t at, std::int64_t value) {
  const auto v = static_cast<std::uint64_t>(value);
  for (std::size_t i = 0; i < 8; ++i) out[at + i] = static_cast<std::uint8_t>(v >> (56 - 8 * i));
}
// Every concord message starts with fingerprint, utime, seq, run_id (big-endian int64).
constexpr std::size_t kSeqAt = 16, kRunIdAt = 24, kHeader = 32;
constexpr std::size_t kKept = 20;

class Fuzzer {
 public:
  Fuzzer(lcm::LCM& lcm, std::uint64_t seed) : lcm_(lcm), rng_(seed) {
    lcm_.subscribe(".*", &Fuzzer::on_message, this);
  }

  void on_message(const lcm::ReceiveBuffer* rbuf, const std::string& channel) {
    if (channel == "LCM_SELF_TEST") return;
    const auto* data = static_cast<const std::uint8_t*>(rbuf->data);
    if (rbuf->data_size < kHeader) return;
    if (sent_.count(channel) && own(data, rbuf->data_size)) return;
    Stream& s = streams_[channel];
    const std::int64_t seq = read_int64(data, kSeqAt);
    if (s.recorded.size() < kKept && seq != 0)
      s.recorded.emplace_back(data, data + rbuf->data_size);
    s.last_seq = std::max(s.last_seq, seq);
    s.run_id = read_int64(data, kRunIdAt);
  }

  /// Publishes one hostile message on the next channel heard.
  void send_one() {
    if (streams_.empty()) return;
    auto it = streams_.begin();
    std::advance(it, static_cast<long>(next_++ % streams_.size()));
    const std::string& channel = it->first;
    Stream& s = it->second;
    if (s.recorded.empty()) return;
    const Bytes& sample = s.recorded[pick(s.recorded.size())];
    Bytes out;
    std::string kind;
    switch (pick(9)) {
      case 0:
        kind = "random bytes";
        out.resize(pick(2048));
        for (auto& b : out) b = static_cast<std::uint8_t>(rng_());
        break;
      case 1:
        kind = "truncated";
        out.assign(sample.begin(), sample.begin() + static_cast<long>(pick(sample.size())));
        break;
      case 2:
        kind = "wrong fingerprint";
        out = sample;
        out[pick(8)] ^= static_cast<std::uint8_t>(1 + pick(255));
        break;
      case 3:
        kind = "garbled replay";
        out = sample;
        if (out.size() <= kHeader) return;
        for (int k = 0; k < 4; ++k)
          out[kHeader + pick(out.size() - kHeader)] = static_cast<std::uint8_t>(rng_());
        break;
      case 4:
        kind = "replay";
        out = sample;
        break;
      case 5: {
        // Valid in every field, with the stream's next seq: only its run id gives it away.
        kind = "another run's message";
        out = sample;
        std::int64_t other = s.run_id;
        while (other == s.run_id) other = static_cast<std::int64_t>(rng_() >> 2);
        write_int64(out, kSeqAt, s.last_seq + 1);
        write_int64(out, kRunIdAt, other);
        break;
      }
      default:
        kind = fresh_invalid(channel, s, out);
        break;
    }
    if (kind.empty()) return;
    mark(out);
    lcm_.publish(channel, out.data(), static_cast<unsigned>(out.size()));
    sent_[channel] = true;
    ++counts_[kind];
  }

  void report() const {
    std::uint64_t total = 0;
    for (const auto& [kind, n] : counts_) total += n;
    std::printf("integration_fuzz_publisher: sent %llu hostile messages on %zu channels:",
                static_cast<unsigned long long>(total), streams_.size());
    for (const auto& [kind, n] : counts_)
      std::printf(" %s %llu,", kind.c_str(), static_cast<unsigned long long>(n));
    std::printf("\n");
  }

 private:
  std::size_t pick(std::size_t n) { return n == 0 ? 0 : static_cast<std::size_t>(rng_() % n); }

  /// A robot state or joint command with the stream's next seq and a value no receiver may use.
  std::string fresh_invalid(const std::string& channel, const Stream& s, Bytes& out) {
    const double bad[] = {std::nan(""), std::numeric_limits<double>::infinity()};
    if (channel == concord::channels::ROBOT_STATE) {
      concord::robot_state_t m;
      if (m.decode(s.recorded.back().data(), 0, static_cast<int>(s.recorded.back().size())) < 0)
        return "";
      m.seq = s.last_seq + 1;
      m.run_id = s.run_id;  // the bus's run: past the run filter, to the validator
      if (pick(3) == 0 && !m.q.empty()) {
        // A huge or negative num_joints, written into the encoded bytes (the generated encoder
        // would read past the arrays).
        out.resize(static_cast<std::size_t>(m.getEncodedSize()));
        m.encode(out.data(), 0, static_cast<int>(out.size()));
        const std::int32_t count = pick(2) ? 1 << 30 : -5;
        // fingerprint, utime, seq, run_id, tick, sim_time, then 13 doubles of the base:
        // num_joints
        const std::size_t at = 8 + 8 * 5 + 8 * (3 + 4 + 3 + 3);
        for (int i = 0; i < 4; ++i)
          out[at + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(count >> (24 - 8 * i));
        return "robot state with a corrupt count";
      }
      const double v = bad[pick(2)];
      if (pick(2)) {
        m.base_position[pick(3)] = v;
      } else if (!m.q.empty()) {
        m.q[pick(m.q.size())] = v;
      }
      out.resize(static_cast<std::size_t>(m.getEncodedSize()));
      m.encode(out.data(), 0, static_cast<int>(out.size()));
      return "robot state with a NaN or Inf";
    }
    if (channel == concord::channels::JOINT_COMMAND) {
      concord::joint_command_t m;
      if (m.decode(s.recorded.back().data(), 0, static_cast<int>(s.recorded.back().size())) < 0 ||
          m.tau_ff.empty())
        return "";
      m.seq = s.last_seq + 1;
      m.run_id = s.run_id;
      m.tau_ff[pick(m.tau_ff.size())] = bad[pick(2)];
      out.resize(static_cast<std::size_t>(m.getEncodedSize()));
      m.encode(out.data(), 0, static_cast<int>(out.size()));
      return "joint command with a NaN or Inf";
    }
    return "";
  }

  // Our own messages come back through the loopback: a marker in their utime tells them apart.
  static constexpr std::uint8_t kMark[4] = {0xf0, 0x0d, 0xfa, 0xce};
  static void mark(Bytes& out) {
    if (out.size() >= 16) std::memcpy(out.data() + 12, kMark, 4);
  }
  static bool own(const std::uint8_t* data, std::size_t size) {
    return size >= 16 && std::memcmp(data + 12, kMark, 4) == 0;
  }

  lcm::LCM& lcm_;
  std::mt19937_64 rng_;
  std::map<std::string, Stream> streams_;
  std::map<std::string, bool> sent_;
  std::map<std::string, std::uint64_t> counts_;
  std::size_t next_ = 0;
};

std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop = true; }

int usage() {
  std::fprintf(stderr,
               "usage: integration_fuzz_publisher --lcm-url URL --duration S [--rate HZ] "
               "[--seed N]\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::string url;
  double duration = 0, rate = 500;
  std::uint64_t seed = 1;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string opt = argv[i];
    if (opt == "--lcm-url") {
      url = argv[i + 1];
    } else if (opt == "--duration") {
      duration = std::atof(argv[i + 1]);
    } else if (opt == "--rate") {
      rate = std::atof(argv[i + 1]);
    } else if (opt == "--seed") {
      seed = std::strtoull(argv[i + 1], nullptr, 10);
    } else {
      return usage();
    }
  }
  if (argc % 2 == 0 || url.empty() || !(duration > 0) || !(rate > 0)) return usage();
  lcm::LCM lcm(url);
  if (!lcm.good()) {
    std::fprintf(stderr, "integration_fuzz_publisher: cannot open LCM at %s\n", url.c_str());
    return 2;
  }
  Fuzzer fuzzer(lcm, seed);
  std::signal(SIGTERM, on_signal);  // then the report, as at the end of --duration
  std::signal(SIGINT, on_signal);
  using Clock = std::chrono::steady_clock;
  const auto end = Clock::now() + std::chrono::duration<double>(duration);
  const auto period = std::chrono::duration<double>(1.0 / rate);
  auto next = Clock::now();
  while (Clock::now() < end && !g_stop) {
    const auto wait = std::chrono::duration_cast<std::chrono::milliseconds>(next - Clock::now());
    lcm.handleTimeout(static_cast<int>(std::max<long>(0, wait.count())));
    if (Clock::now() >= next) {
      fuzzer.send_one();
      next += std::chrono::duration_cast<Clock::duration>(period);
    }
  }
  fuzzer.report();
  return 0;
}
