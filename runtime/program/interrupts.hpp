#pragma once
// Ctrl-C for a program: while an Interrupts lives, SIGINT and SIGTERM only
// set a flag that the program's loops read; the program then stops its robot
// and closes its link itself (a Link's close() sends STOP, ENABLE 0 and
// CLOSE). Libraries never install handlers: only the program knows what
// stopping means for it, and a test process must keep its own.

#include <chrono>
#include <csignal>

namespace tino::program {

class Interrupts {
 public:
  Interrupts();   // one at a time per process
  ~Interrupts();  // the previous handlers back
  Interrupts(const Interrupts&) = delete;
  Interrupts& operator=(const Interrupts&) = delete;

  bool requested() const;
  int signal() const;  // the signal that came, 0 before any
  // Sleeps until a signal came or the timeout passed; requested().
  bool wait_for(std::chrono::milliseconds timeout) const;

 private:
  struct sigaction previous_int_ {}, previous_term_ {};
};

}  // namespace tino::program
