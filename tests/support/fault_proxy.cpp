#include "support/fault_proxy.hpp"

#include <chrono>

namespace tino::test {

namespace asio = boost::asio;
using tcp = asio::ip::tcp;

struct FaultProxy::Pipe : std::enable_shared_from_this<Pipe> {
  FaultProxy& proxy;
  std::shared_ptr<tcp::socket> from, to;
  FaultCounts* counts;
  std::array<std::uint8_t, 1024> buffer{};
  std::vector<std::uint8_t> out;
  std::chrono::steady_clock::time_point window = std::chrono::steady_clock::now();
  unsigned in_window = 0;

  Pipe(FaultProxy& p, std::shared_ptr<tcp::socket> f, std::shared_ptr<tcp::socket> t, FaultCounts* c)
      : proxy(p), from(std::move(f)), to(std::move(t)), counts(c) {}

  void pump() {
    from->async_read_some(asio::buffer(buffer), [self = shared_from_this()](boost::system::error_code ec, std::size_t n) {
      if (ec) {
        boost::system::error_code ignored;
        self->to->shutdown(tcp::socket::shutdown_both, ignored);
        return;
      }
      self->damage(n);
      if (self->out.empty()) return self->pump();
      asio::async_write(*self->to, asio::buffer(self->out), [self](boost::system::error_code ec, std::size_t) {
        if (!ec) self->pump();
      });
    });
  }

  void damage(std::size_t n) {
    out.assign(buffer.begin(), buffer.begin() + static_cast<std::ptrdiff_t>(n));
    std::lock_guard lock(proxy.mutex_);
    ++counts->chunks;
    counts->bytes += n;
    if (proxy.byte_rate_ > 0) return damage_bytes();
    damage_chunk(n);
  }

  void damage_bytes() {
    auto& rng = proxy.rng_;
    std::uniform_real_distribution<double> draw(0, 1);
    std::vector<std::uint8_t> kept;
    kept.reserve(out.size());
    for (std::uint8_t byte : out) {
      const double u = draw(rng);
      if (u < proxy.byte_rate_ / 2) {
        kept.push_back(static_cast<std::uint8_t>(byte ^ (1 + std::uniform_int_distribution<int>(0, 254)(rng))));
        ++counts->corrupted;
      } else if (u < proxy.byte_rate_) {
        ++counts->dropped;
      } else {
        kept.push_back(byte);
      }
    }
    out = std::move(kept);
  }

  void damage_chunk(std::size_t n) {
    auto& rng = proxy.rng_;
    const auto now = std::chrono::steady_clock::now();
    if (now - window > std::chrono::seconds(1)) {
      window = now;
      in_window = 0;
    }
    if (in_window >= proxy.max_per_second_ || std::uniform_real_distribution<double>(0, 1)(rng) >= proxy.rate_) return;
    ++in_window;
    std::uniform_int_distribution<std::size_t> at(0, n - 1);
    const auto i = at(rng);
    const auto len = std::min<std::size_t>(n - i, 1 + std::uniform_int_distribution<std::size_t>(0, 7)(rng));
    switch (std::uniform_int_distribution<int>(0, 3)(rng)) {
      case 0:
        out[i] ^= static_cast<std::uint8_t>(1 + std::uniform_int_distribution<int>(0, 254)(rng));
        ++counts->corrupted;
        break;
      case 1:
        out.erase(out.begin() + static_cast<std::ptrdiff_t>(i), out.begin() + static_cast<std::ptrdiff_t>(i + len));
        ++counts->dropped;
        break;
      case 2:
        out.insert(out.begin() + static_cast<std::ptrdiff_t>(i), out.begin() + static_cast<std::ptrdiff_t>(i),
                   out.begin() + static_cast<std::ptrdiff_t>(i + len));
        ++counts->duplicated;
        break;
      default:
        out.resize(i);
        ++counts->truncated;
        break;
    }
  }
};

FaultProxy::FaultProxy(unsigned short upstream_port, double rate, std::uint64_t seed, unsigned max_per_second)
    : acceptor_(io_, tcp::endpoint(asio::ip::address_v4::loopback(), 0)),
      upstream_port_(upstream_port),
      rate_(rate),
      max_per_second_(max_per_second),
      rng_(seed) {
  port_ = acceptor_.local_endpoint().port();
  accept();
  thread_ = std::thread([this] { io_.run(); });
}

FaultProxy::FaultProxy(unsigned short upstream_port, ByteFaults faults, std::uint64_t seed)
    : FaultProxy(upstream_port, 0.0, seed, 0) {
  std::lock_guard lock(mutex_);  // the proxy's thread reads it under the lock
  byte_rate_ = faults.rate;
}

FaultProxy::~FaultProxy() {
  asio::post(io_, [this] {
    boost::system::error_code ignored;
    acceptor_.close(ignored);
    for (auto& s : sockets_) s->close(ignored);
    io_.stop();
  });
  thread_.join();
}

void FaultProxy::accept() {
  acceptor_.async_accept([this](boost::system::error_code ec, tcp::socket client) {
    if (ec) return;
    auto downstream = std::make_shared<tcp::socket>(std::move(client));
    auto upstream = std::make_shared<tcp::socket>(io_);
    upstream->connect(tcp::endpoint(asio::ip::address_v4::loopback(), upstream_port_), ec);
    if (!ec) {
      sockets_.push_back(downstream);
      sockets_.push_back(upstream);
      std::make_shared<Pipe>(*this, upstream, downstream, &to_client_)->pump();
      std::make_shared<Pipe>(*this, downstream, upstream, &to_server_)->pump();
    }
    accept();
  });
}

FaultCounts FaultProxy::to_client() const {
  std::lock_guard lock(mutex_);
  return to_client_;
}
FaultCounts FaultProxy::to_server() const {
  std::lock_guard lock(mutex_);
  return to_server_;
}

}  // namespace tino::test
