#include "pioneer/link.hpp"

#include <future>
#include <thread>

#include "pioneer/published_state.hpp"
#include "pioneer/session.hpp"

namespace tino::pioneer {

namespace asio = boost::asio;
using Clock = std::chrono::steady_clock;

std::string_view to_string(LinkStatus status) {
  switch (status) {
    case LinkStatus::idle: return "idle";
    case LinkStatus::connecting: return "connecting";
    case LinkStatus::connected: return "connected";
    case LinkStatus::lost: return "lost";
    case LinkStatus::failed: return "failed";
    case LinkStatus::closed: return "closed";
  }
  return "?";
}

// The link's thread and what runs on it: the session, ticked every 10 ms,
// and the published state the caller's threads read.
struct Link::Impl {
  explicit Impl(LinkOptions o)
      : options(std::move(o)),
        log(options.log ? options.log : stderr_log_sink("pioneer link"), options.log_interval),
        session(io, options, log, published),
        tick_timer(io),
        close_timer(io) {}

  LinkOptions options;
  RateLimitedLog log;
  asio::io_context io;
  PublishedState published;
  Session session;
  std::optional<asio::executor_work_guard<asio::io_context::executor_type>> work;
  std::thread thread;
  asio::steady_timer tick_timer, close_timer;

  void start_thread() {
    if (thread.joinable()) return;
    io.restart();
    work.emplace(io.get_executor());
    tick();
    thread = std::thread([this] { io.run(); });
  }

  void tick() {
    tick_timer.expires_after(std::chrono::milliseconds(10));
    tick_timer.async_wait([this](const boost::system::error_code& ec) {
      if (ec) return;
      session.tick(Clock::now());
      tick();
    });
  }

  // Gives the goodbye packets until `until` to leave, then lets go.
  void finish_close(std::promise<void>* done, Clock::time_point until) {
    if (session.goodbye_sent() || Clock::now() > until) {
      session.finish();
      tick_timer.cancel();
      close_timer.cancel();
      done->set_value();
      return;
    }
    close_timer.expires_after(std::chrono::milliseconds(5));
    close_timer.async_wait([this, done, until](const boost::system::error_code&) { finish_close(done, until); });
  }
};

template <class F>
void Link::post(F f) {
  asio::post(impl_->io, [i = impl_.get(), f = std::move(f)]() mutable { f(*i); });
}

Link::Link(LinkOptions options) : impl_(std::make_unique<Impl>(std::move(options))) {}

Link::~Link() { close(); }

void Link::start() {
  impl_->start_thread();
  post([](Impl& i) { i.session.connect(); });
}

LinkStatus Link::connect_and_wait(std::chrono::milliseconds timeout) {
  start();
  return impl_->published.wait_for_status(
      [](LinkStatus s) { return s == LinkStatus::connected || s == LinkStatus::failed; }, timeout);
}

void Link::reconnect() {
  if (!impl_->thread.joinable()) return start();
  post([](Impl& i) {
    i.published.count([](LinkCounters& c) { ++c.reconnects; });
    i.session.connect();
  });
}

void Link::close() {
  auto& i = *impl_;
  if (!i.thread.joinable()) return;
  std::promise<void> flushed;
  asio::post(i.io, [&i, &flushed] {
    i.session.say_goodbye();
    i.finish_close(&flushed, Clock::now() + std::chrono::milliseconds(500));
  });
  flushed.get_future().wait();
  i.work.reset();
  i.io.stop();
  i.thread.join();
  i.published.set_status(LinkStatus::closed);
}

LinkStatus Link::status() const { return impl_->published.status(); }
std::string Link::last_error() const { return impl_->published.error(); }
std::optional<RobotIdentity> Link::identity() const { return impl_->published.identity(); }
std::optional<RobotParams> Link::params() const { return impl_->published.params(); }
RobotState Link::state() const { return impl_->published.state(); }
LinkCounters Link::counters() const { return impl_->published.counters(); }
bool Link::wait_for_sip(std::uint64_t after, std::chrono::milliseconds timeout) const {
  return impl_->published.wait_for_sip(after, timeout);
}
void Link::on_lost(std::function<void(std::string_view)> callback) { impl_->published.on_lost(std::move(callback)); }
void Link::on_sip(std::function<void(const RobotState&)> callback) { impl_->published.on_sip(std::move(callback)); }

void Link::set_velocity(double mm_s) {
  post([mm_s](Impl& i) { i.session.set_velocity(mm_s); });
}
void Link::set_rot_velocity(double rad_s) {
  post([rad_s](Impl& i) { i.session.set_rot_velocity(rad_s); });
}
void Link::set_heading(double rad) {
  post([rad](Impl& i) { i.session.set_heading(rad); });
}
void Link::set_wheel_velocities(double left, double right) {
  post([left, right](Impl& i) { i.session.set_wheel_velocities(left, right); });
}
void Link::stop() {
  post([](Impl& i) { i.session.stop(); });
}
void Link::set_sonar(bool on) {
  post([on](Impl& i) { i.session.set_sonar(on); });
}
void Link::reset_odometry() {
  post([](Impl& i) { i.session.reset_odometry(); });
}
void Link::send(Packet packet) {
  post([packet = std::move(packet)](Impl& i) { i.session.send(packet); });
}

}  // namespace tino::pioneer
