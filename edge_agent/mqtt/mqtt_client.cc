#include "edge_agent/mqtt/mqtt_client.h"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstring>
#include <deque>
#include <fmt/format.h>
#include <unistd.h>
#include <mosquitto.h>
#include <mutex>
#include <set>
#include <thread>

namespace plugtherm::edge::mqtt {

Result<BrokerAddress> ParseBrokerUrl(const std::string& url) {
  BrokerAddress a;
  std::string rest;
  if (url.rfind("mqtt://", 0) == 0) {
    rest = url.substr(7);
  } else if (url.rfind("mqtts://", 0) == 0) {
    rest = url.substr(8);
    a.tls = true;
    a.port = 8883;
  } else {
    return Status::InvalidArgument(fmt::format("broker url '{}' must start with mqtt:// or mqtts://", url));
  }
  if (!rest.empty() && rest.back() == '/') rest.pop_back();
  const size_t colon = rest.rfind(':');
  a.host = rest.substr(0, colon);
  if (colon != std::string::npos) {
    const std::string port = rest.substr(colon + 1);
    char* end = nullptr;
    const long p = std::strtol(port.c_str(), &end, 10);
    if (port.empty() || *end != '\0' || p < 1 || p > 65535)
      return Status::InvalidArgument(fmt::format("broker url '{}': port must be 1..65535", url));
    a.port = static_cast<int>(p);
  }
  if (a.host.empty() || a.host.find('/') != std::string::npos)
    return Status::InvalidArgument(fmt::format("broker url '{}' has no host", url));
  return a;
}

namespace {

class MosquittoClient final : public Client {
 public:
  ~MosquittoClient() override {
    if (mosq_ == nullptr) return;
    mosquitto_disconnect(mosq_);
    // The queued publishes (a clean "offline") and the DISCONNECT go out on the network thread:
    // give it until the disconnect is done, or 2 s.
    for (int i = 0; i < 200 && connected_ && network_.joinable(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    if (network_.joinable()) {
      {
        std::lock_guard<std::mutex> lock(mu_);
        stopping_ = true;
      }
      stop_cv_.notify_all();
      network_.join();
    }
    mosquitto_destroy(mosq_);
  }

  Status Init(const ClientOptions& o) {
    static std::once_flag init;
    std::call_once(init, [] { mosquitto_lib_init(); });
    mosq_ = mosquitto_new(o.client_id.c_str(), true, this);
    if (mosq_ == nullptr) return Status::Internal("mqtt: mosquitto_new failed");
    mosquitto_connect_callback_set(mosq_, &OnConnect);
    mosquitto_disconnect_callback_set(mosq_, &OnDisconnect);
    mosquitto_message_callback_set(mosq_, &OnMessage);
    // Our thread drives the loop (Network), so publishing from the agent's thread is safe.
    mosquitto_threaded_set(mosq_, true);
    // Small messages at once: with Nagle's algorithm a command or a lockstep answer waits for
    // the peer's delayed ACK (about 40 ms each way).
    mosquitto_int_option(mosq_, MOSQ_OPT_TCP_NODELAY, 1);
    if (o.broker.tls) {
      if (Status s = SetTls(o.tls); !s.ok()) return s;
    }
    mosquitto_log_callback_set(mosq_, &OnLog);
    if (!o.username.empty()) mosquitto_username_pw_set(mosq_, o.username.c_str(), o.password.empty() ? nullptr : o.password.c_str());
    if (!o.will_topic.empty()) {
      const int rc = mosquitto_will_set(mosq_, o.will_topic.c_str(), static_cast<int>(o.will_payload.size()),
                                        o.will_payload.data(), 1, true);
      if (rc != MOSQ_ERR_SUCCESS) return Error("will", rc);
    }
    // A broker that is not up yet, or refused (TLS), is not an error: the network thread keeps
    // trying. A malformed host is.
    const int rc = mosquitto_connect_async(mosq_, o.broker.host.c_str(), o.broker.port, o.keepalive_s);
    if (rc == MOSQ_ERR_INVAL || rc == MOSQ_ERR_NOMEM) return Error("connect", rc);
    if (rc != MOSQ_ERR_SUCCESS) PushError(Error("connect", rc).message());
    network_ = std::thread([this] { Network(); });
    return Status::Ok();
  }

  Status Publish(const std::string& topic, const std::string& payload, bool retain) override {
    const int rc = mosquitto_publish(mosq_, nullptr, topic.c_str(), static_cast<int>(payload.size()), payload.data(), 1, retain);
    return rc == MOSQ_ERR_SUCCESS ? Status::Ok() : Error("publish " + topic, rc);
  }

  Status Subscribe(const std::string& topic) override {
    bool connected = false;
    {
      // Under the lock OnConnect takes its snapshot in: the topic is in it, or we subscribe here.
      std::lock_guard<std::mutex> lock(mu_);
      topics_.insert(topic);
      connected = connected_;
    }
    if (!connected) return Status::Ok();
    const int rc = mosquitto_subscribe(mosq_, nullptr, topic.c_str(), 1);
    return rc == MOSQ_ERR_SUCCESS ? Status::Ok() : Error("subscribe " + topic, rc);
  }

  bool connected() const override { return connected_; }

  bool Take(Event& e) override {
    std::lock_guard<std::mutex> lock(mu_);
    if (events_.empty()) return false;
    e = std::move(events_.front());
    events_.pop_front();
    return true;
  }

  bool Wait(std::chrono::milliseconds timeout) override {
    std::unique_lock<std::mutex> lock(mu_);
    return cv_.wait_for(lock, timeout, [this] { return !events_.empty(); });
  }

 private:
  // Peer verification on, and the host name checked against the certificate (tls_insecure off).
  Status SetTls(const TlsFiles& t) {
    auto opt = [](const std::string& f) { return f.empty() ? nullptr : f.c_str(); };
    for (const std::string* f : {&t.ca_file, &t.cert_file, &t.key_file})
      if (!f->empty() && access(f->c_str(), R_OK) != 0)
        return Status::IoError(fmt::format("mqtt tls: cannot read {}: {}", *f, std::strerror(errno)));
    const char* ca_path = t.ca_file.empty() ? "/etc/ssl/certs" : nullptr;
    if (int rc = mosquitto_tls_set(mosq_, opt(t.ca_file), ca_path, opt(t.cert_file), opt(t.key_file), nullptr); rc != MOSQ_ERR_SUCCESS)
      return Error("tls", rc);
    if (int rc = mosquitto_tls_opts_set(mosq_, 1 /* SSL_VERIFY_PEER */, nullptr, nullptr); rc != MOSQ_ERR_SUCCESS) return Error("tls", rc);
    mosquitto_tls_insecure_set(mosq_, false);
    return Status::Ok();
  }

  static Status Error(const std::string& what, int rc) {
    return Status::IoError(fmt::format("mqtt {}: {}", what, rc == MOSQ_ERR_ERRNO ? std::strerror(errno) : mosquitto_strerror(rc)));
  }

  // libmosquitto's own loop_forever gives up for good after a refused TLS handshake or a
  // protocol error; a thermostat must not, so the loop and its reconnects (1 s, doubling to
  // 30 s) are ours. Stopping wakes the back-off at once.
  void Network() {
    std::chrono::seconds delay(1);
    for (;;) {
      const int rc = mosquitto_loop(mosq_, 100, 1);
      {
        std::unique_lock<std::mutex> lock(mu_);
        if (stopping_) return;
        if (rc == MOSQ_ERR_SUCCESS) {
          if (connected_) delay = std::chrono::seconds(1);
          continue;
        }
        stop_cv_.wait_for(lock, delay, [this] { return stopping_; });
        if (stopping_) return;
      }
      delay = std::min(delay * 2, std::chrono::seconds(30));
      // Non-blocking: a host that drops SYNs must not hold the thread (and a stopping agent) for minutes.
      if (int r = mosquitto_reconnect_async(mosq_); r != MOSQ_ERR_SUCCESS && r != MOSQ_ERR_ERRNO) PushError(Error("reconnect", r).message());
    }
  }

  void PushError(std::string line) {
    Event e;
    e.kind = Event::Kind::kError;
    e.payload = std::move(line);
    Push(std::move(e));
  }

  // Bounded: an agent busy retraining must not let a chatty broker fill the memory. The oldest
  // message goes first; its topic will publish again.
  void Push(Event e) {
    {
      std::lock_guard<std::mutex> lock(mu_);
      if (events_.size() >= kMaxQueued) events_.pop_front();
      events_.push_back(std::move(e));
    }
    cv_.notify_one();
  }

  // libmosquitto's thread from here on: queue and return.
  static void OnConnect(struct mosquitto* m, void* self_ptr, int rc) {
    auto* self = static_cast<MosquittoClient*>(self_ptr);
    if (rc == 0) {
      std::set<std::string> topics;
      {
        std::lock_guard<std::mutex> lock(self->mu_);
        self->connected_ = true;
        topics = self->topics_;
      }
      for (const std::string& t : topics) mosquitto_subscribe(m, nullptr, t.c_str(), 1);
    }
    Event e;
    e.kind = Event::Kind::kConnected;
    e.code = rc;
    self->Push(std::move(e));
  }
  static void OnDisconnect(struct mosquitto*, void* self_ptr, int rc) {
    auto* self = static_cast<MosquittoClient*>(self_ptr);
    self->connected_ = false;
    Event e;
    e.kind = Event::Kind::kDisconnected;
    e.code = rc;
    self->Push(std::move(e));
  }
  static void OnLog(struct mosquitto*, void* self_ptr, int level, const char* line) {
    if ((level & MOSQ_LOG_ERR) && line != nullptr) static_cast<MosquittoClient*>(self_ptr)->PushError(line);
  }
  static void OnMessage(struct mosquitto*, void* self_ptr, const struct mosquitto_message* m) {
    Event e;
    e.kind = Event::Kind::kMessage;
    e.topic = m->topic;
    if (m->payloadlen > 0) e.payload.assign(static_cast<const char*>(m->payload), static_cast<size_t>(m->payloadlen));
    static_cast<MosquittoClient*>(self_ptr)->Push(std::move(e));
  }

  static constexpr size_t kMaxQueued = 4096;
  struct mosquitto* mosq_ = nullptr;
  std::atomic<bool> connected_{false};
  std::mutex mu_;
  std::condition_variable cv_;
  std::condition_variable stop_cv_;
  bool stopping_ = false;  // under mu_
  std::thread network_;
  std::deque<Event> events_;
  std::set<std::string> topics_;
};

}  // namespace

Result<std::unique_ptr<Client>> Client::Start(const ClientOptions& options) {
  auto client = std::make_unique<MosquittoClient>();
  if (Status s = client->Init(options); !s.ok()) return s;
  return std::unique_ptr<Client>(std::move(client));
}

}  // namespace plugtherm::edge::mqtt
