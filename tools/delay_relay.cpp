// concord_delay_relay: forwards one multicast group's UDP datagrams between two network interfaces
// after a fixed delay, in both directions: a network hop with latency, for the two-host setup
// (tools/two_hosts.sh, docs/faults.md; the kernel here has no netem). Each side has its own
// socket, bound to its interface (SO_BINDTODEVICE, so it hears that side only), which also sends
// what the other side heard, with multicast loopback off so that the relay never hears itself.
#include <arpa/inet.h>
#include <net/if.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <deque>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/cli/cli.hpp"

namespace {

using Clock = std::chrono::steady_clock;

std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop = true; }

[[noreturn]] void fail(const std::string& what) {
  throw std::runtime_error(what + ": " + std::strerror(errno));
}

in_addr interface_address(int fd, const std::string& name) {
  ifreq req{};
  std::snprintf(req.ifr_name, sizeof req.ifr_name, "%s", name.c_str());
  if (ioctl(fd, SIOCGIFADDR, &req) != 0) fail("interface " + name + " has no IPv4 address");
  return reinterpret_cast<const sockaddr_in*>(&req.ifr_addr)->sin_addr;
}

/// One side of the relay: a socket that hears the group on one interface and sends on it.
struct Side {
  std::string interface;
  int fd = -1;
  sockaddr_in group{};
  /// What this side heard, to be sent on the other side at its due time.
  struct Datagram {
    Clock::time_point due;
    std::vector<char> bytes;
  };
  std::deque<Datagram> queue;
  std::uint64_t heard = 0, sent = 0, send_errors = 0;
  double worst_lateness_s = 0;  ///< the largest time a datagram was sent after its due time
};

void open_side(Side& side, const in_addr& group, int port) {
  side.fd = socket(AF_INET, SOCK_DGRAM, 0);
  if (side.fd < 0) fail("socket");
  const int one = 1, zero = 0, ttl = 1;
  setsockopt(side.fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  if (setsockopt(side.fd, SOL_SOCKET, SO_BINDTODEVICE, side.interface.c_str(),
                 static_cast<socklen_t>(side.interface.size())) != 0)
    fail("SO_BINDTODEVICE " + side.interface + " (needs root)");
  const int buffer = 4 << 20;  // a burst of answers must not overflow while a datagram waits
  setsockopt(side.fd, SOL_SOCKET, SO_RCVBUF, &buffer, sizeof buffer);
  sockaddr_in any{};
  any.sin_family = AF_INET;
  any.sin_port = htons(static_cast<std::uint16_t>(port));
  any.sin_addr = group;  // bound to the group: only its datagrams
  if (bind(side.fd, reinterpret_cast<const sockaddr*>(&any), sizeof any) != 0) fail("bind");
  const in_addr local = interface_address(side.fd, side.interface);
  ip_mreq membership{};
  membership.imr_multiaddr = group;
  membership.imr_interface = local;
  if (setsockopt(side.fd, IPPROTO_IP, IP_ADD_MEMBERSHIP, &membership, sizeof membership) != 0)
    fail("joining the group on " + side.interface);
  if (setsockopt(side.fd, IPPROTO_IP, IP_MULTICAST_IF, &local, sizeof local) != 0 ||
      setsockopt(side.fd, IPPROTO_IP, IP_MULTICAST_LOOP, &zero, sizeof zero) != 0 ||
      setsockopt(side.fd, IPPROTO_IP, IP_MULTICAST_TTL, &ttl, sizeof ttl) != 0)
    fail("multicast options on " + side.interface);
  side.group = any;
}

/// Reads every datagram waiting on `from` into its queue, due after `delay`.
void hear(Side& from, Clock::duration delay) {
  std::vector<char> buffer(65536);
  for (;;) {
    const ssize_t n = recv(from.fd, buffer.data(), buffer.size(), MSG_DONTWAIT);
    if (n < 0) {
      if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) return;
      fail("recv on " + from.interface);
    }
    from.queue.push_back(
        {Clock::now() + delay, std::vector<char>(buffer.begin(), buffer.begin() + n)});
    ++from.heard;
  }
}

/// Sends on `to` what `from` heard and is due.
void forward_due(Side& from, Side& to) {
  const auto now = Clock::now();
  while (!from.queue.empty() && from.queue.front().due <= now) {
    const auto& d = from.queue.front();
    from.worst_lateness_s =
        std::max(from.worst_lateness_s, std::chrono::duration<double>(now - d.due).count());
    if (sendto(to.fd, d.bytes.data(), d.bytes.size(), 0,
               reinterpret_cast<const sockaddr*>(&to.group), sizeof to.group) < 0) {
      ++from.send_errors;
    } else {
      ++from.sent;
    }
    from.queue.pop_front();
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::string group_text = "239.255.76.67", side_a, side_b;
  int port = 7667;
  double delay_ms = 1.0;
  concord::cli::Parser cl(
      "concord_delay_relay", "--a IFACE --b IFACE [--group ADDR] [--port P] [--delay-ms D]",
      "Forwards the UDP datagrams of one multicast group (an LCM URL's address and port) heard on\n"
      "interface A to interface B, and those heard on B to A, each after D ms: a network hop\n"
      "with latency between two network namespaces (tools/two_hosts.sh). Needs root\n"
      "(SO_BINDTODEVICE). Prints what it forwarded when stopped (SIGINT or SIGTERM).");
  cl.option("--a", side_a, "IFACE", "one side's interface")
      .option("--b", side_b, "IFACE", "the other side's interface")
      .option("--group", group_text, "ADDR", "the multicast group (default 239.255.76.67)")
      .option("--port", port, "P", "the UDP port (default 7667)")
      .option("--delay-ms", delay_ms, "D", "the delay each way, ms (default 1)")
      .require("--a")
      .require("--b")
      .epilog("Exit status: 0 stopped by a signal, 1 a socket could not be set up, 2 bad usage.");
  if (int code = 0; !concord::cli::parse_or_exit(cl, argc, argv, code)) return code;
  in_addr group{};
  if (inet_pton(AF_INET, group_text.c_str(), &group) != 1 || !IN_MULTICAST(ntohl(group.s_addr))) {
    std::fprintf(stderr, "concord_delay_relay: --group %s: not an IPv4 multicast address\n",
                 group_text.c_str());
    return 2;
  }
  if (port < 1 || port > 65535 || !(delay_ms >= 0 && delay_ms <= 1000)) {
    std::fprintf(stderr,
                 "concord_delay_relay: --port %d, --delay-ms %g: a port 1-65535, a delay 0-1000 "
                 "ms\n",
                 port, delay_ms);
    return 2;
  }
  Side a, b;
  a.interface = side_a;
  b.interface = side_b;
  try {
    open_side(a, group, port);
    open_side(b, group, port);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "concord_delay_relay: %s\n", e.what());
    return 1;
  }
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  const auto delay = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double, std::milli>(delay_ms));
  std::printf("concord_delay_relay: %s:%d between %s and %s, %.3f ms each way\n",
              group_text.c_str(), port, side_a.c_str(), side_b.c_str(), delay_ms);
  std::fflush(stdout);
  pollfd fds[2] = {{a.fd, POLLIN, 0}, {b.fd, POLLIN, 0}};
  try {
    while (!g_stop) {
      // Sleep until a datagram arrives or the next one is due (ppoll: microseconds).
      auto wait = std::chrono::microseconds(100000);
      for (const Side* s : {&a, &b}) {
        if (!s->queue.empty()) {
          wait = std::min(wait, std::chrono::duration_cast<std::chrono::microseconds>(
                                    s->queue.front().due - Clock::now()));
        }
      }
      wait = std::max(wait, std::chrono::microseconds(0));
      const timespec timeout{static_cast<time_t>(wait.count() / 1000000),
                             static_cast<long>(wait.count() % 1000000) * 1000};
      if (ppoll(fds, 2, &timeout, nullptr) < 0 && errno != EINTR) fail("ppoll");
      if (fds[0].revents & POLLIN) hear(a, delay);
      if (fds[1].revents & POLLIN) hear(b, delay);
      forward_due(a, b);
      forward_due(b, a);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "concord_delay_relay: %s\n", e.what());
    return 1;
  }
  for (const auto& [from, to] : {std::pair{&a, &b}, std::pair{&b, &a}}) {
    std::printf(
        "concord_delay_relay: %s -> %s: %llu heard, %llu forwarded, %llu send errors, %zu "
        "still queued, worst lateness %.3f ms\n",
        from->interface.c_str(), to->interface.c_str(),
        static_cast<unsigned long long>(from->heard), static_cast<unsigned long long>(from->sent),
        static_cast<unsigned long long>(from->send_errors), from->queue.size(),
        1e3 * from->worst_lateness_s);
  }
  return 0;
}
