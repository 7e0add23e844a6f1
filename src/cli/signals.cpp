#include "signals.hpp"

#include "tvsolve/report/output_file.hpp"

#include <csignal>
#include <signal.h>

namespace tvsolve::cli {
namespace {

std::atomic<bool> g_interrupt{false};
volatile std::sig_atomic_t g_graceful = 0;
volatile std::sig_atomic_t g_signals = 0;  // signals received so far
static_assert(std::atomic<bool>::is_always_lock_free, "the flag is set from a signal handler");

extern "C" void on_signal(int sig) {
  if (g_graceful && g_signals++ == 0) {
    g_interrupt.store(true);
    return;
  }
  report::remove_temporaries_now();
  std::signal(sig, SIG_DFL);
  std::raise(sig);  // delivered when the handler returns: the default action ends the process
}

}  // namespace

void handle_signals(bool graceful) {
  g_graceful = graceful ? 1 : 0;
  struct sigaction action {};
  action.sa_handler = on_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = 0;  // no SA_RESTART: a blocking write returns EINTR and is retried by us
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  // A file-size limit (ulimit -f) makes write() fail with EFBIG, reported as
  // any write error, instead of killing the process mid-file.
  std::signal(SIGXFSZ, SIG_IGN);
}

const std::atomic<bool>& interrupt_flag() { return g_interrupt; }

void raise_interrupt() { g_interrupt.store(true); }

}  // namespace tvsolve::cli
