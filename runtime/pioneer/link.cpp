#include "pioneer/link.hpp"

#include "pioneer/link_impl.hpp"

namespace tino::pioneer {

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

Link::Link(LinkOptions options) : impl_(std::make_unique<Impl>(std::move(options))) {}

Link::~Link() { close(); }

void Link::start() {
  impl_->start_thread();
  asio::post(impl_->io, [i = impl_.get()] { i->begin_connect(); });
}

LinkStatus Link::connect_and_wait(std::chrono::milliseconds timeout) {
  start();
  std::unique_lock lock(impl_->mutex);
  impl_->changed.wait_for(lock, timeout, [&] {
    return impl_->status == LinkStatus::connected || impl_->status == LinkStatus::failed;
  });
  return impl_->status;
}

void Link::reconnect() {
  if (!impl_->thread.joinable()) return start();
  asio::post(impl_->io, [i = impl_.get()] {
    {
      std::lock_guard lock(i->mutex);
      ++i->counters.reconnects;
    }
    i->begin_connect();
  });
}

void Link::close() {
  auto& i = *impl_;
  if (!i.thread.joinable()) return;
  std::promise<void> flushed;
  asio::post(i.io, [&i, &flushed] {
    i.say_goodbye();
    i.finish_close(&flushed, Clock::now() + std::chrono::milliseconds(500));
  });
  flushed.get_future().wait();
  i.work.reset();
  i.io.stop();
  i.thread.join();
  i.set_status(LinkStatus::closed);
}

LinkStatus Link::status() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->status;
}
std::string Link::last_error() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->error;
}
std::optional<RobotIdentity> Link::identity() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->identity;
}
std::optional<RobotParams> Link::params() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->params;
}
RobotState Link::state() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->state;
}
LinkCounters Link::counters() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->counters;
}
bool Link::terminate_requested() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->terminate;
}
void Link::on_lost(std::function<void(std::string_view)> callback) {
  std::lock_guard lock(impl_->mutex);
  impl_->lost_callback = std::move(callback);
}
void Link::on_sip(std::function<void(const RobotState&)> callback) {
  std::lock_guard lock(impl_->mutex);
  impl_->sip_callback = std::move(callback);
}

template <class F>
void Link::post(F f) {
  asio::post(impl_->io, [i = impl_.get(), f = std::move(f)]() mutable { f(*i); });
}

void Link::set_velocity(double mm_s) {
  post([mm_s](Impl& i) {
    if (i.motion.mode != Impl::Motion::Mode::drive) i.motion = {Impl::Motion::Mode::drive, {}, {}, {}, 0, 0};
    i.motion.vel = mm_s;
    if (i.phase == Impl::Phase::running) i.write(make_command(Command::vel, static_cast<int>(std::lround(mm_s))));
  });
}
void Link::set_rot_velocity(double rad_s) {
  post([rad_s](Impl& i) {
    if (i.motion.mode != Impl::Motion::Mode::drive) i.motion = {Impl::Motion::Mode::drive, {}, {}, {}, 0, 0};
    i.motion.rot_vel = rad_s;
    i.motion.heading.reset();
    if (i.phase == Impl::Phase::running) i.write(make_command(Command::rvel, wire_degrees(rad_s)));
  });
}
void Link::set_heading(double rad) {
  post([rad](Impl& i) {
    if (i.motion.mode != Impl::Motion::Mode::drive) i.motion = {Impl::Motion::Mode::drive, {}, {}, {}, 0, 0};
    i.motion.heading = rad;
    i.motion.rot_vel.reset();
    if (i.phase == Impl::Phase::running) i.write(make_command(Command::head, wire_degrees(rad)));
  });
}
void Link::set_wheel_velocities(double left, double right) {
  post([left, right](Impl& i) {
    i.motion = {Impl::Motion::Mode::wheels, {}, {}, {}, left, right};
    if (i.phase == Impl::Phase::running) i.send_motion();
  });
}
void Link::stop() {
  post([](Impl& i) {
    i.motion = {};
    i.motion.mode = Impl::Motion::Mode::stopped;
    if (i.phase == Impl::Phase::running || i.phase == Impl::Phase::lost) i.write(make_command(Command::stop));
  });
}
void Link::set_sonar(bool on) {
  post([on](Impl& i) {
    i.options.sonar = on;
    if (i.phase == Impl::Phase::running) i.write(make_command(Command::sonar, on ? 1 : 0));
  });
}
void Link::reset_odometry() {
  post([](Impl& i) {
    if (i.phase != Impl::Phase::running) return;
    i.write(make_command(Command::seto));
    i.interpreter->expect_jump();
  });
}
void Link::send(Packet packet) {
  post([packet = std::move(packet)](Impl& i) {
    if (i.phase == Impl::Phase::running) i.write(packet);
  });
}

}  // namespace tino::pioneer
