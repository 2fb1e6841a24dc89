// Test helper: a real mosquitto broker (Debian's mosquitto package) on a free loopback port,
// in its own folder, that a test can stop and start again on the same port.
#pragma once

#include <arpa/inet.h>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <netinet/in.h>
#include <string>
#include <sys/socket.h>
#include <thread>
#include <unistd.h>

#include "zone_sim/distributed/child_process.h"

namespace plugtherm::testing {

inline constexpr char kMosquittoBin[] = "/usr/sbin/mosquitto";

// A port the kernel just handed out; free unless someone takes it in between.
inline int FreeLoopbackPort() {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = 0;
  bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a);
  socklen_t len = sizeof a;
  getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
  close(fd);
  return ntohs(a.sin_port);
}

inline bool Accepts(int port) {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = htons(static_cast<uint16_t>(port));
  const bool ok = connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
  close(fd);
  return ok;
}

class MosquittoBroker {
 public:
  // `tls_options`: the listener's cafile/certfile/keyfile (and require_certificate) lines, for
  // an mqtts:// broker; empty: plain MQTT.
  explicit MosquittoBroker(std::filesystem::path dir, std::string tls_options = "")
      : dir_(std::move(dir)), port_(FreeLoopbackPort()), tls_(!tls_options.empty()) {
    std::filesystem::create_directories(dir_);
    std::ofstream(dir_ / "mosquitto.conf") << "listener " << port_ << " 127.0.0.1\n" << tls_options
                                           << "allow_anonymous true\npersistence false\nset_tcp_nodelay true\n";
  }
  // Starts it and waits until it accepts connections.
  bool Start() {
    process_ = std::make_unique<sim::distributed::ChildProcess>(
        "mosquitto", std::vector<std::string>{kMosquittoBin, "-c", (dir_ / "mosquitto.conf").string()},
        (dir_ / "mosquitto.log").string());
    if (!process_->Start().ok()) return false;
    for (int i = 0; i < 200; ++i) {
      if (Accepts(port_)) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(25));
    }
    return false;
  }
  void Stop() {
    if (process_) process_->Stop();
    process_.reset();
  }
  int port() const { return port_; }
  std::string url() const { return std::string(tls_ ? "mqtts" : "mqtt") + "://127.0.0.1:" + std::to_string(port_); }

 private:
  std::filesystem::path dir_;
  int port_;
  bool tls_;
  std::unique_ptr<sim::distributed::ChildProcess> process_;
};

}  // namespace plugtherm::testing
