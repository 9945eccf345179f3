#include "program/interrupts.hpp"

#include <stdexcept>
#include <thread>

namespace tino::program {

namespace {

// All a signal handler may touch.
volatile std::sig_atomic_t g_signal = 0;
volatile std::sig_atomic_t g_installed = 0;

extern "C" void on_signal(int signal) { g_signal = signal; }

}  // namespace

Interrupts::Interrupts() {
  if (g_installed) throw std::logic_error("Interrupts: one at a time per process");
  g_installed = 1;
  g_signal = 0;
  struct sigaction action {};
  action.sa_handler = on_signal;
  sigemptyset(&action.sa_mask);
  // Blocking reads and waits are restarted; the loops poll the flag anyway.
  action.sa_flags = SA_RESTART;
  sigaction(SIGINT, &action, &previous_int_);
  sigaction(SIGTERM, &action, &previous_term_);
}

Interrupts::~Interrupts() {
  sigaction(SIGINT, &previous_int_, nullptr);
  sigaction(SIGTERM, &previous_term_, nullptr);
  g_installed = 0;
}

bool Interrupts::requested() const { return g_signal != 0; }

int Interrupts::signal() const { return g_signal; }

bool Interrupts::wait_for(std::chrono::milliseconds timeout) const {
  const auto until = std::chrono::steady_clock::now() + timeout;
  // A handler can do nothing but set the flag, so waiting is polling it; 1 ms
  // is far below what a person pressing Ctrl-C notices.
  while (!requested() && std::chrono::steady_clock::now() < until)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  return requested();
}

}  // namespace tino::program
