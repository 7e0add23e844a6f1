#include "tvsolve/report/interrupts.hpp"

#include "tvsolve/report/output_file.hpp"

#include <csignal>
#include <signal.h>
#include <unistd.h>

namespace tvsolve::report {
namespace {

std::atomic<bool> g_interrupt{false};
volatile std::sig_atomic_t g_graceful = 0;
volatile std::sig_atomic_t g_signals = 0;  // signals received so far
static_assert(std::atomic<bool>::is_always_lock_free, "the flag is set from a signal handler");

volatile std::sig_atomic_t g_from_parent = 0;  // the first signal came from our parent

extern "C" void on_signal(int sig, siginfo_t* info, void*) {
  if (g_graceful && g_signals++ == 0) {
    g_from_parent = info && info->si_pid == getppid() ? 1 : 0;
    g_interrupt.store(true);
    return;
  }
  remove_temporaries_now();
  std::signal(sig, SIG_DFL);
  std::raise(sig);  // delivered when the handler returns: the default action ends the process
}

}  // namespace

void handle_signals(bool graceful) {
  g_graceful = graceful ? 1 : 0;
  struct sigaction action {};
  action.sa_sigaction = on_signal;
  sigemptyset(&action.sa_mask);
  // SA_SIGINFO: the sender, for interrupted_by_parent(). No SA_RESTART: a blocking write
  // returns EINTR and is retried by us.
  action.sa_flags = SA_SIGINFO;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  // A file-size limit (ulimit -f) makes write() fail with EFBIG, reported as
  // any write error, instead of killing the process mid-file.
  std::signal(SIGXFSZ, SIG_IGN);
}

std::atomic<bool>& interrupt_flag() { return g_interrupt; }

bool interrupted_by_parent() { return g_interrupt.load() && g_from_parent != 0; }

}  // namespace tvsolve::report
