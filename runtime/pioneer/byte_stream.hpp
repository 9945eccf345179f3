#pragma once
// A byte stream over any Asio stream (TCP socket, serial port, the master
// side of a pseudo-terminal), with an ordered write queue. Shared I/O glue of
// the link and the simulator; all calls happen on the stream's io_context.

#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <type_traits>
#include <vector>

// Boost 1.74's asio/awaitable.hpp uses std::exchange without including
// <utility>; g++ 12 in C++20 mode then fails. Include it first.
#include <utility>

#include <boost/asio.hpp>

namespace tino::pioneer {

class ByteStream {
 public:
  using Handler = std::function<void(const boost::system::error_code&, std::size_t)>;
  virtual ~ByteStream() = default;
  virtual void async_read_some(boost::asio::mutable_buffer buffer, Handler handler) = 0;
  virtual void async_write(boost::asio::const_buffer buffer, Handler handler) = 0;
  virtual void close() = 0;
  // Serial ports only; others ignore it.
  virtual void set_baud_rate(unsigned) {}
};

template <class Stream>
class AsioByteStream final : public ByteStream {
 public:
  explicit AsioByteStream(Stream stream) : stream_(std::move(stream)) {}
  void async_read_some(boost::asio::mutable_buffer buffer, Handler handler) override {
    stream_.async_read_some(buffer, std::move(handler));
  }
  void async_write(boost::asio::const_buffer buffer, Handler handler) override {
    boost::asio::async_write(stream_, buffer, std::move(handler));
  }
  void close() override {
    boost::system::error_code ignored;
    stream_.close(ignored);
  }
  void set_baud_rate(unsigned rate) override {
    if constexpr (std::is_same_v<Stream, boost::asio::serial_port>) {
      boost::system::error_code ignored;
      stream_.set_option(boost::asio::serial_port_base::baud_rate(rate), ignored);
    }
  }
  Stream& stream() { return stream_; }

 private:
  Stream stream_;
};

// Writes whole buffers one after another; `on_error` hears the first failure.
// Owned through a shared_ptr so that a pending write keeps it alive.
class WriteQueue : public std::enable_shared_from_this<WriteQueue> {
 public:
  WriteQueue(std::shared_ptr<ByteStream> stream, std::function<void(const boost::system::error_code&)> on_error)
      : stream_(std::move(stream)), on_error_(std::move(on_error)) {}
  void send(std::vector<std::uint8_t> bytes) {
    queue_.push_back(std::move(bytes));
    if (queue_.size() == 1) write_front();
  }
  bool idle() const { return queue_.empty(); }
  std::size_t pending() const { return queue_.size(); }
  void drop_pending() { if (queue_.size() > 1) queue_.erase(queue_.begin() + 1, queue_.end()); }

 private:
  void write_front() {
    stream_->async_write(boost::asio::buffer(queue_.front()),
                         [self = shared_from_this()](const boost::system::error_code& ec, std::size_t) {
                           if (ec) {
                             self->queue_.clear();
                             if (self->on_error_) self->on_error_(ec);
                             return;
                           }
                           self->queue_.pop_front();
                           if (!self->queue_.empty()) self->write_front();
                         });
  }
  std::shared_ptr<ByteStream> stream_;
  std::function<void(const boost::system::error_code&)> on_error_;
  std::deque<std::vector<std::uint8_t>> queue_;
};

}  // namespace tino::pioneer
