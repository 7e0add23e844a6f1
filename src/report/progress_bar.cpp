#include "tvsolve/report/progress_bar.hpp"
#include "tvsolve/c_locale.hpp"

#include <sys/ioctl.h>
#include <unistd.h>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>

namespace tvsolve::report {
namespace {

constexpr auto kRedrawPeriod = std::chrono::milliseconds(100);

std::string duration_text(double seconds) {
  char buffer[32];
  if (seconds < 60)
    c_snprintf(buffer, sizeof buffer, "%.1f s", seconds);
  else if (seconds < 3600)
    c_snprintf(buffer, sizeof buffer, "%dm%02ds", static_cast<int>(seconds / 60),
                  static_cast<int>(seconds) % 60);
  else
    c_snprintf(buffer, sizeof buffer, "%dh%02dm", static_cast<int>(seconds / 3600),
                  static_cast<int>(seconds / 60) % 60);
  return buffer;
}

int terminal_columns() {
  winsize size{};
  if (ioctl(STDERR_FILENO, TIOCGWINSZ, &size) == 0 && size.ws_col > 0) return size.ws_col;
  return 80;
}

}  // namespace

bool stderr_is_terminal() {
  const char* term = std::getenv("TERM");
  return isatty(STDERR_FILENO) == 1 && !(term && std::strcmp(term, "dumb") == 0);
}

std::string progress_line(const std::string& label, long done, long total, const std::string& unit,
                          double seconds, int width) {
  TextStream out;
  out << label << ' ';
  if (total > 0) {
    constexpr int kBar = 20;
    const long shown = std::clamp(done, 0L, total);
    const int filled =
        static_cast<int>(kBar * static_cast<double>(shown) / static_cast<double>(total));
    out << '[' << std::string(filled, '#') << std::string(kBar - filled, '.') << "] " << done << '/'
        << total << ' ' << unit;
  } else {
    out << done << ' ' << unit;
  }
  if (seconds > 0 && done > 0) {
    const double rate = static_cast<double>(done) / seconds;
    char buffer[32];
    c_snprintf(buffer, sizeof buffer, rate >= 100 && rate < 1e6 ? "%.0f" : "%.3g", rate);
    out << "  " << buffer << ' ' << unit << "/s";
    if (total > 0 && done < total)
      out << "  ETA " << duration_text(static_cast<double>(total - done) / rate);
  }
  std::string line = out.str();
  if (width > 0 && static_cast<int>(line.size()) > width)
    line.resize(static_cast<std::size_t>(width));
  return line;
}

ProgressBar::ProgressBar(std::string label, long total, std::string unit, bool enabled,
                         double delay_seconds)
    : label_(std::move(label)),
      unit_(std::move(unit)),
      total_(total),
      enabled_(enabled),
      start_(std::chrono::steady_clock::now()),
      next_draw_(start_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                              std::chrono::duration<double>(delay_seconds))) {}

ProgressBar::~ProgressBar() { finish(); }

void ProgressBar::set_total(long total) { total_ = total; }

std::function<void(long, long)> ProgressBar::tracker() {
  return [this](long done, long total) {
    set_total(total);
    advance(done - this->done());
  };
}

void ProgressBar::set_detail(std::string detail) {
  std::lock_guard<std::mutex> lock(mutex_);
  detail_ = std::move(detail);
}

void ProgressBar::advance(long n) {
  done_ += n;
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now < next_draw_) return;
  std::unique_lock<std::mutex> lock(mutex_, std::try_to_lock);
  if (lock.owns_lock() && !finished_ && now >= next_draw_) draw(now);
}

void ProgressBar::draw(std::chrono::steady_clock::time_point now) {
  const double seconds = std::chrono::duration<double>(now - start_).count();
  // The last column stays empty: writing into it makes some terminals wrap.
  const int width = terminal_columns() - 1;
  std::string line = progress_line(label_, done_.load(), total_.load(), unit_, seconds, width);
  // The detail only where it fits whole: a number cut in half would mislead.
  if (!detail_.empty() && static_cast<int>(line.size() + 2 + detail_.size()) <= width)
    line += "  " + detail_;
  std::fprintf(stderr, "\r%s\x1b[K", line.c_str());
  std::fflush(stderr);
  drawn_ = true;
  next_draw_ = now + kRedrawPeriod;
}

void ProgressBar::finish() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (finished_) return;
  finished_ = true;
  if (drawn_) {
    std::fputs("\r\x1b[K", stderr);
    std::fflush(stderr);
  }
}

std::string run_progress_detail(const Sample& sample) {
  // Short, so that the bar and this fit 80 columns.
  char buffer[64];
  c_snprintf(buffer, sizeof buffer, "res %.2e", sample.residual);
  std::string detail = buffer;
  if (sample.iterations > 0) detail += "  " + std::to_string(sample.iterations) + " iter";
  return detail;
}

RunProgress::RunProgress(std::string label, bool enabled)
    : label_(std::move(label)), enabled_(enabled) {}

void RunProgress::on_start(const Problem&, const SimulateOptions& options) {
  bar_ = std::make_unique<ProgressBar>(label_, options.sample_count(), "samples", enabled_);
}

void RunProgress::on_sample(const Sample& sample, const Eigen::VectorXd&) {
  if (!bar_) return;
  if (enabled_) bar_->set_detail(run_progress_detail(sample));
  bar_->advance();
}

void RunProgress::on_finish(const Summary&) {
  if (bar_) bar_->finish();
}

}  // namespace tvsolve::report
