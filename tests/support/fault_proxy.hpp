#pragma once
// A TCP proxy for tests: sits between the link and the simulator on
// 127.0.0.1 and damages the bytes going through, seeded. Two plans: damaged
// chunks at a bounded rate (a flipped byte, a dropped run, a duplicated run,
// a cut-off tail), or every byte corrupted or dropped with a probability (a
// noisy radio modem, the fault tests' 1% both ways).

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <random>
#include <thread>
#include <utility>

#include <boost/asio.hpp>

namespace tino::test {

// Byte faults count bytes; chunk faults count chunks.
struct FaultCounts {
  std::uint64_t corrupted = 0, dropped = 0, duplicated = 0, truncated = 0, chunks = 0, bytes = 0;
  std::uint64_t total() const { return corrupted + dropped + duplicated + truncated; }
};

// Each byte, both ways, is corrupted (XOR with 1..255) with probability
// `rate` / 2 and dropped with probability `rate` / 2.
struct ByteFaults {
  double rate = 0.01;
};

class FaultProxy {
 public:
  // `rate`: probability that a chunk is damaged; at most `max_per_second`
  // faults per direction, so a test cannot drown the link by bad luck.
  FaultProxy(unsigned short upstream_port, double rate, std::uint64_t seed, unsigned max_per_second = 20);
  FaultProxy(unsigned short upstream_port, ByteFaults faults, std::uint64_t seed);
  ~FaultProxy();
  unsigned short port() const { return port_; }
  FaultCounts to_client() const;  // faults in the robot -> link direction
  FaultCounts to_server() const;

 private:
  struct Pipe;
  void accept();
  boost::asio::io_context io_;
  boost::asio::ip::tcp::acceptor acceptor_;
  unsigned short upstream_port_, port_ = 0;
  double rate_;
  unsigned max_per_second_;
  double byte_rate_ = 0;  // > 0: the byte plan
  std::mt19937_64 rng_;
  mutable std::mutex mutex_;
  FaultCounts to_client_, to_server_;
  std::vector<std::shared_ptr<boost::asio::ip::tcp::socket>> sockets_;
  std::thread thread_;
};

}  // namespace tino::test
