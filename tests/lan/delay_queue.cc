// A slow link where the kernel has no tc netem: every packet a netfilter rule puts on NFQUEUE
// queue N (iptables -j NFQUEUE, or nft's queue) is held D ms plus a uniform random [0, J] ms, then
// accepted.
//   plugtherm-delay-queue --queue N --delay-ms D [--jitter-ms J] [--seed S]
// Each packet's release time is drawn on its own, so a jitter wider than the spacing of two
// packets lets the later one overtake (the kernel takes verdicts in any order). Prints "ready"
// once the queue is bound; on SIGTERM or SIGINT it prints what it did and exits 0.
// Errors (a bad argument, the queue taken or unavailable) print a message and exit 2 or 1.
//
// The queue is bound without NFQA_CFG_F_FAIL_OPEN and the test's rule without --queue-bypass: if this
// program dies, or falls behind by more than the queue holds, the kernel drops the packets
// instead of sending them on undelayed, so a broken delay shows as a failed run, never as a
// run that passed without the delay.
#include <arpa/inet.h>
#include <libnetfilter_queue/libnetfilter_queue.h>
#include <linux/netfilter.h>
#include <poll.h>
#include <sys/signalfd.h>
#include <sys/socket.h>

#include <cerrno>
#include <charconv>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <functional>
#include <queue>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "core/util/random.h"
#include "core/util/status.h"

namespace {

using plugtherm::Result;
using plugtherm::Status;
using Clock = std::chrono::steady_clock;

struct Options {
  uint16_t queue = 0;
  uint32_t delay_ms = 0;
  uint32_t jitter_ms = 0;
  uint64_t seed = 1;
};

template <typename T>
Status ParseNumber(std::string_view name, std::string_view text, T& out) {
  auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
  if (ec != std::errc() || end != text.data() + text.size()) {
    return Status::InvalidArgument(std::string(name) + " must be a non-negative integer in range, not '" +
                                   std::string(text) + "'");
  }
  return Status::Ok();
}

Result<Options> ParseOptions(int argc, char** argv) {
  Options options;
  bool have_queue = false, have_delay = false;
  for (int i = 1; i < argc; i += 2) {
    std::string_view name = argv[i];
    if (i + 1 >= argc) return Status::InvalidArgument(std::string(name) + " needs a value");
    std::string_view value = argv[i + 1];
    Status status;
    if (name == "--queue") {
      status = ParseNumber(name, value, options.queue);
      have_queue = true;
    } else if (name == "--delay-ms") {
      status = ParseNumber(name, value, options.delay_ms);
      have_delay = true;
    } else if (name == "--jitter-ms") {
      status = ParseNumber(name, value, options.jitter_ms);
    } else if (name == "--seed") {
      status = ParseNumber(name, value, options.seed);
    } else {
      return Status::InvalidArgument("unknown argument '" + std::string(name) + "'");
    }
    if (!status.ok()) return status;
  }
  if (!have_queue || !have_delay) return Status::InvalidArgument("--queue and --delay-ms are required");
  return options;
}

struct Held {
  Clock::time_point release;
  uint32_t packet_id;
  uint64_t arrival;      // order of arrival, to tell when one packet overtook another
  uint32_t destination;  // IPv4 destination; 0 for anything else
  bool operator>(const Held& other) const { return release > other.release; }
};

struct Counts {
  uint64_t released = 0;
  uint64_t overtaken = 0;  // released after a later packet to the same destination
  size_t most_held = 0;
  uint64_t receive_errors = 0;
};

struct Queue {
  explicit Queue(const Options& o) : options(o), random(o.seed) {}
  Options options;
  plugtherm::Random random;
  uint64_t arrivals = 0;
  std::priority_queue<Held, std::vector<Held>, std::greater<>> held;
  std::unordered_map<uint32_t, uint64_t> last_released;  // destination -> latest arrival released
  Counts counts;
};

int OnPacket(nfq_q_handle*, nfgenmsg*, nfq_data* data, void* context) {
  auto& q = *static_cast<Queue*>(context);
  const nfqnl_msg_packet_hdr* header = nfq_get_msg_packet_hdr(data);
  if (header == nullptr) return 0;
  unsigned char* payload = nullptr;
  uint32_t destination = 0;
  if (nfq_get_payload(data, &payload) >= 20 && (payload[0] >> 4) == 4) std::memcpy(&destination, payload + 16, 4);
  auto hold = std::chrono::duration<double, std::milli>(q.options.delay_ms + q.random.Uniform(0, q.options.jitter_ms));
  q.held.push({Clock::now() + std::chrono::duration_cast<Clock::duration>(hold), ntohl(header->packet_id), q.arrivals++,
               destination});
  if (q.held.size() > q.counts.most_held) q.counts.most_held = q.held.size();
  return 0;
}

// Accepts every packet whose time has come; returns the poll timeout until the next one (-1: none).
int ReleaseDue(Queue& q, nfq_q_handle* handle) {
  while (!q.held.empty()) {
    auto wait = q.held.top().release - Clock::now();
    if (wait > Clock::duration::zero()) {
      // Rounded up: waking early would only spin.
      return static_cast<int>(std::chrono::ceil<std::chrono::milliseconds>(wait).count());
    }
    Held packet = q.held.top();
    q.held.pop();
    (void)nfq_set_verdict(handle, packet.packet_id, NF_ACCEPT, 0, nullptr);  // a stale id only loses that packet
    auto [last, fresh] = q.last_released.try_emplace(packet.destination, packet.arrival);
    if (!fresh) {
      if (packet.arrival < last->second) q.counts.overtaken++;
      else last->second = packet.arrival;
    }
    q.counts.released++;
  }
  return -1;
}

Status Run(Queue& q) {
  nfq_handle* library = nfq_open();
  if (library == nullptr) return Status::IoError(std::string("nfq_open: ") + std::strerror(errno));
  nfq_q_handle* handle = nfq_create_queue(library, q.options.queue, &OnPacket, &q);
  if (handle == nullptr) {
    nfq_close(library);
    return Status::IoError("--queue " + std::to_string(q.options.queue) +
                           ": cannot bind (taken by another program, or no NFQUEUE here): " + std::strerror(errno));
  }
  // The first 20 bytes are the IPv4 header, enough for the destination.
  if (nfq_set_mode(handle, NFQNL_COPY_PACKET, 20) < 0 || nfq_set_queue_maxlen(handle, 1 << 16) < 0) {
    nfq_destroy_queue(handle);
    nfq_close(library);
    return Status::IoError(std::string("configuring the queue: ") + std::strerror(errno));
  }
  int fd = nfq_fd(library);
  int buffer = 4 << 20;  // a burst of discovery traffic must not overflow the socket
  (void)setsockopt(fd, SOL_SOCKET, SO_RCVBUFFORCE, &buffer, sizeof buffer);  // root only; the default copes with less

  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGTERM);
  sigaddset(&signals, SIGINT);
  sigprocmask(SIG_BLOCK, &signals, nullptr);
  int signal_fd = signalfd(-1, &signals, 0);
  if (signal_fd < 0) {
    nfq_destroy_queue(handle);
    nfq_close(library);
    return Status::IoError(std::string("signalfd: ") + std::strerror(errno));
  }
  std::printf("ready\n");
  std::fflush(stdout);

  std::vector<char> message(1 << 16);
  pollfd fds[2] = {{fd, POLLIN, 0}, {signal_fd, POLLIN, 0}};
  Status status;
  for (;;) {
    int timeout = ReleaseDue(q, handle);
    if (poll(fds, 2, timeout) < 0 && errno != EINTR) {
      status = Status::IoError(std::string("poll: ") + std::strerror(errno));
      break;
    }
    if (fds[1].revents & POLLIN) break;
    if (fds[0].revents & POLLIN) {
      ssize_t n = recv(fd, message.data(), message.size(), MSG_DONTWAIT);
      if (n > 0) {
        nfq_handle_packet(library, message.data(), static_cast<int>(n));
      } else if (n < 0 && errno == ENOBUFS) {
        q.counts.receive_errors++;  // the kernel dropped what did not fit the socket
      }
    }
  }
  nfq_destroy_queue(handle);
  nfq_close(library);
  return status;
}

}  // namespace

int main(int argc, char** argv) {
  Result<Options> options = ParseOptions(argc, argv);
  if (!options.ok()) {
    std::fprintf(stderr, "plugtherm-delay-queue: %s\n", options.status().message().c_str());
    return 2;
  }
  Queue q(*options);
  std::printf("plugtherm-delay-queue: queue %u, delay %u ms + uniform [0, %u] ms, seed %llu\n", q.options.queue,
              q.options.delay_ms, q.options.jitter_ms, static_cast<unsigned long long>(q.options.seed));
  Status status = Run(q);
  if (!status.ok()) {
    std::fprintf(stderr, "plugtherm-delay-queue: %s\n", status.message().c_str());
    return 1;
  }
  std::printf("plugtherm-delay-queue: released %llu packets, %llu overtaken by a later one to the same address, "
              "at most %zu held at once, %llu receive overruns\n",
              static_cast<unsigned long long>(q.counts.released), static_cast<unsigned long long>(q.counts.overtaken),
              q.counts.most_held, static_cast<unsigned long long>(q.counts.receive_errors));
  return 0;
}
