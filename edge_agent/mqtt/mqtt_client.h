// A small MQTT client for the edge agent, over libmosquitto (Debian's libmosquitto-dev).
//
// The network runs on the client's own thread. libmosquitto's callbacks do nothing but queue an Event;
// the agent's loop takes events with Take/Wait, so no agent state is touched from that thread
// and nothing throws through a callback. The client connects in the background and reconnects
// on its own (1 s, backing off to 30 s) when the broker goes away; every subscription is
// renewed on each connect. Publish while disconnected returns an error, it is not queued.
#pragma once

#include <chrono>
#include <memory>
#include <string>

#include "core/util/status.h"

namespace plugtherm::edge::mqtt {

// "mqtt://host:port" (port 1883 when left out) or "mqtts://host:port" (TLS, port 8883).
struct BrokerAddress {
  std::string host;
  int port = 1883;
  bool tls = false;
};
Result<BrokerAddress> ParseBrokerUrl(const std::string& url);

// For an mqtts:// broker. The broker's certificate must chain to ca_file (empty: the system's
// CAs in /etc/ssl/certs) and name the host connected to; a client certificate is sent when
// cert_file and key_file are given.
struct TlsFiles {
  std::string ca_file, cert_file, key_file;
};

struct ClientOptions {
  BrokerAddress broker;
  TlsFiles tls;
  std::string client_id;
  std::string username, password;  // empty: anonymous
  // Published by the broker, retained, when this client vanishes without disconnecting.
  std::string will_topic, will_payload;
  int keepalive_s = 30;
};

struct Event {
  // kError: libmosquitto's own error line (a refused TLS handshake, an unreachable host), which
  // the reconnecting network thread would otherwise keep to itself.
  enum class Kind { kConnected, kDisconnected, kMessage, kError } kind = Kind::kMessage;
  std::string topic, payload;  // kMessage; kError: payload is the line
  int code = 0;                // kConnected: CONNACK code; kDisconnected: libmosquitto reason
};

class Client {
 public:
  static Result<std::unique_ptr<Client>> Start(const ClientOptions& options);
  virtual ~Client() = default;
  // QoS 1. An error when not connected or the payload is refused by libmosquitto.
  virtual Status Publish(const std::string& topic, const std::string& payload, bool retain) = 0;
  // Subscribes now if connected and on every later connect (QoS 1).
  virtual Status Subscribe(const std::string& topic) = 0;
  virtual bool connected() const = 0;
  // The oldest queued event, if any; Wait blocks up to `timeout` for one.
  virtual bool Take(Event& event) = 0;
  virtual bool Wait(std::chrono::milliseconds timeout) = 0;
};

}  // namespace plugtherm::edge::mqtt
