#include "tvsolve/report/gnuplot.hpp"
#include "tvsolve/c_locale.hpp"

#include "tvsolve/config.hpp"
#include "tvsolve/printable.hpp"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace tvsolve::report {

namespace {

// What a child process wrote and how it ended.
struct ProcessOutput {
  bool started = false;  // false: the program could not be run (spawn_error says why)
  bool timed_out = false;  // killed for running past its time
  int spawn_error = 0;
  int exit_status = -1;  // the exit code; -1 when it did not exit normally
  std::string out, err;
};

void close_fd(int& fd) {
  if (fd >= 0) ::close(fd);
  fd = -1;
}

// Runs argv[0] (searched on PATH) with the argument vector `argv` — no shell —
// writing `input` to its standard input and collecting its standard output and
// error. Its stdin is one end of a socket pair, so that a child that stops
// reading early gives EPIPE to send(MSG_NOSIGNAL) instead of SIGPIPE to us.
// Past `seconds` the child's process group (it leads its own) is killed.
ProcessOutput run_process(const std::vector<std::string>& argv, const std::string& input,
                          double seconds) {
  ProcessOutput result;
  int in[2] = {-1, -1}, out[2] = {-1, -1}, err[2] = {-1, -1};
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, in) != 0 ||
      ::pipe2(out, O_CLOEXEC) != 0 || ::pipe2(err, O_CLOEXEC) != 0) {
    result.spawn_error = errno;
    for (int* fds : {in, out, err}) close_fd(fds[0]), close_fd(fds[1]);
    return result;
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, in[1], STDIN_FILENO);
  posix_spawn_file_actions_adddup2(&actions, out[1], STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, err[1], STDERR_FILENO);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  // Its own process group, so that a timeout kills what it started too.
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP);
  posix_spawnattr_setpgroup(&attributes, 0);
  pid_t pid = -1;
  const int spawned = posix_spawnp(&pid, args[0], &actions, &attributes, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attributes);
  close_fd(in[1]);
  close_fd(out[1]);
  close_fd(err[1]);
  if (spawned != 0) {
    result.spawn_error = spawned;
    close_fd(in[0]);
    close_fd(out[0]);
    close_fd(err[0]);
    return result;
  }
  result.started = true;

  // Feed stdin and drain stdout and stderr together: a large script and a
  // large PNG would otherwise fill the buffers and block both sides.
  std::size_t written = 0;
  if (input.empty()) close_fd(in[0]);
  char buffer[1 << 16];
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                            std::chrono::duration<double>(seconds));
  while (in[0] >= 0 || out[0] >= 0 || err[0] >= 0) {
    pollfd fds[3] = {{in[0], POLLOUT, 0}, {out[0], POLLIN, 0}, {err[0], POLLIN, 0}};
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      ::kill(-pid, SIGKILL);
      result.timed_out = true;
      break;
    }
    const int ready = ::poll(fds, 3, static_cast<int>(std::min<long long>(left.count() + 1, 60000)));
    if (ready < 0) {
      if (errno == EINTR) continue;
      break;
    }
    if (in[0] >= 0 && (fds[0].revents & (POLLOUT | POLLERR | POLLHUP))) {
      const std::size_t chunk = std::min<std::size_t>(input.size() - written, sizeof buffer);
      const ssize_t n = ::send(in[0], input.data() + written, chunk, MSG_NOSIGNAL | MSG_DONTWAIT);
      if (n > 0) written += static_cast<std::size_t>(n);
      if ((n < 0 && errno != EAGAIN && errno != EINTR) || written == input.size()) close_fd(in[0]);
    }
    for (int i = 1; i < 3; ++i) {
      int& fd = i == 1 ? out[0] : err[0];
      if (fd < 0 || !(fds[i].revents & (POLLIN | POLLERR | POLLHUP))) continue;
      const ssize_t n = ::read(fd, buffer, sizeof buffer);
      if (n > 0)
        (i == 1 ? result.out : result.err).append(buffer, static_cast<std::size_t>(n));
      else if (n == 0 || errno != EINTR)
        close_fd(fd);
    }
  }
  close_fd(in[0]);
  close_fd(out[0]);
  close_fd(err[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFEXITED(status)) result.exit_status = WEXITSTATUS(status);
  return result;
}

// The figure's program text — `using` expressions, styles (`lc rgb '#d62728'`), the key's
// place, a range — is written by code, not given by a user; still, none may end its command,
// start another or run a program: no control byte (a newline), `;`, `"`, backquote, `@`,
// backslash, nor a call of system(); quotes only in pairs.
const std::string& program_text(const std::string& text, const char* what) {
  // Its quotes in pairs: an odd one would turn the next gnuplot_string inside out.
  bool plain = text.find("system") == std::string::npos &&
               std::count(text.begin(), text.end(), '\'') % 2 == 0;
  for (unsigned char c : text)
    plain = plain && c >= 0x20 && c < 0x7f && c != ';' && c != '"' && c != '`' && c != '@' &&
            c != '\\';
  if (!plain)
    throw std::invalid_argument(std::string("figure: the ") + what + " '" + printable(text) +
                                "' is not plain gnuplot program text");
  return text;
}

// A `using` field: a column number becomes $N; on a log axis, values ≤ 0 become NaN.
std::string field(const std::string& expression, bool log_axis) {
  const bool column =
      !expression.empty() && expression.find_first_not_of("0123456789") == std::string::npos;
  const std::string value = column ? "$" + expression : program_text(expression, "expression");
  return log_axis ? "(" + value + " > 0 ? " + value + " : NaN)" : "(" + value + ")";
}

// Each table as a datablock $D0, $D1, … in the order of the figure's map.
void write_datablocks(TextStream& gp, const Figure& figure) {
  int index = 0;
  char number[32];
  for (const auto& [name, table] : figure.data) {
    gp << "$D" << index++ << " << EOD\n";
    for (const auto& row : table.rows) {
      for (std::size_t j = 0; j < row.size(); ++j) {
        // gnuplot reads NaN as a missing point; %.10g is what the data files had.
        if (std::isnan(row[j]))
          c_snprintf(number, sizeof number, "NaN");
        else
          c_snprintf(number, sizeof number, "%.10g", row[j]);
        gp << (j ? "," : "") << number;
      }
      gp << '\n';
    }
    gp << "EOD\n";
  }
}

std::string datablock(const Figure& figure, const std::string& name) {
  const auto it = figure.data.find(name);
  if (it == figure.data.end())
    throw std::invalid_argument("figure '" + figure.file + "': a series names table '" + name +
                                "', which the figure does not hold");
  return "$D" + std::to_string(std::distance(figure.data.begin(), it));
}

void write_plot(TextStream& gp, const Figure& figure, const Plot& plot) {
  bool three_d = false;
  for (const Series& s : plot.series) three_d = three_d || !s.z.empty();
  gp << "unset logscale\nset format x '% h'\nset format y '% h'\nset size noratio\n"
     << "set title " << gnuplot_string(plot.title) << "\nset xlabel " << gnuplot_string(plot.xlabel)
     << "\nset ylabel " << gnuplot_string(plot.ylabel) << "\nset zlabel "
     << gnuplot_string(plot.zlabel) << "\n";
  if (plot.log_x) gp << "set logscale x\nset format x '10^{%L}'\n";
  if (plot.log_y) gp << "set logscale y\nset format y '10^{%L}'\n";
  gp << "set xtics norotate\n"
     << (plot.yrange.empty() ? std::string("set autoscale y")
                             : "set yrange " + program_text(plot.yrange, "range"))
     << "\n";
  if (plot.equal_axes)
    gp << (three_d ? "set view equal xy\n" : "set size ratio -1\nset xtics rotate by 45 right\n");
  // A key below the plot needs room under the x label, which gnuplot does not leave by itself.
  gp << (plot.key == "off" ? std::string("unset key") : "set key default\nset key " + program_text(plot.key, "key"))
     << (plot.key.rfind("below", 0) == 0 ? "\nset bmargin 8" : "\nunset bmargin") << "\n";
  if (plot.series.empty()) {  // an empty frame keeps the grid's layout
    gp << "unset logscale\nset format x '% h'\nset format y '% h'\n"
       << "set xrange [0:1]\nset yrange [0:1]\nunset key\n"
       << "set label 1 'no data' at graph 0.5, graph 0.5 center\nplot NaN\n"
       << "unset label 1\nset autoscale x\n";
    return;
  }
  gp << (three_d ? "set ticslevel 0\nsplot " : "plot ");
  for (std::size_t i = 0; i < plot.series.size(); ++i) {
    const Series& s = plot.series[i];
    gp << (i ? ", " : "");
    if (s.data.empty()) {
      gp << program_text(s.y, "function");
    } else {
      gp << datablock(figure, s.data) << " using " << field(s.x, plot.log_x) << ':'
         << field(s.y, plot.log_y);
      if (three_d) gp << ':' << field(s.z, false);
    }
    gp << " with " << program_text(s.style, "style") << " title " << gnuplot_string(s.title);
  }
  gp << "\n";
}

// gnuplot's first line of complaint, for the error message: its errors read
// "line N: what", after an echo of the command and a caret.
std::string first_complaint(const std::string& err) {
  std::istringstream lines(err);
  std::string line, last;
  while (std::getline(lines, line)) {
    const auto start = line.find_first_not_of(" \t^");
    if (start == std::string::npos) continue;
    last = line.substr(start);
    if (last.rfind("line ", 0) == 0 || last.find("rror") != std::string::npos) return last;
  }
  return last.empty() ? "no message" : last;
}

}  // namespace

std::string gnuplot_string(const std::string& text) {
  // printable() leaves no byte below 0x20 (no newline, no NUL, no carriage return) nor DEL:
  // nothing can end the line, and so the command, inside the literal. In a single-quoted
  // string gnuplot expands neither backslashes, nor `backquotes`, nor @macros; a quote
  // is written twice.
  std::string out = "'";
  for (char c : printable(text)) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

double gnuplot_timeout_seconds() {
  const char* given = std::getenv("TVSOLVE_GNUPLOT_TIMEOUT");
  if (!given) return 300.0;
  const double seconds = parse_double(given, "TVSOLVE_GNUPLOT_TIMEOUT");
  if (!(seconds > 0))
    throw std::invalid_argument("TVSOLVE_GNUPLOT_TIMEOUT = " + printable(given) +
                                " must be a number of seconds > 0");
  return seconds;
}

bool gnuplot_available() {
  const ProcessOutput p = run_process({"gnuplot", "--version"}, "", gnuplot_timeout_seconds());
  return p.started && !p.timed_out && p.exit_status == 0;
}

bool is_svg(const Figure& figure) {
  const std::string& f = figure.file;
  return f.size() >= 4 && f.compare(f.size() - 4, 4, ".svg") == 0;
}

std::string gnuplot_script(const Figure& figure) {
  if (figure.plots.empty() || figure.columns < 1)
    throw std::invalid_argument("figure '" + figure.file + "': nothing to draw");
  const int cols = std::min<int>(figure.columns, static_cast<int>(figure.plots.size()));
  const int rows = (static_cast<int>(figure.plots.size()) + cols - 1) / cols;
  TextStream gp;
  // The gd terminal writes palette PNGs, several times smaller than pngcairo's for dense traces.
  gp << "set terminal " << (is_svg(figure) ? "svg dynamic" : "png") << " size "
     << cols * figure.cell_width << ',' << rows * figure.cell_height + 30
     << " enhanced font 'DejaVu Sans,10'\n"
     << "set datafile separator ','\n";
  write_datablocks(gp, figure);
  gp << "set grid\nset multiplot layout " << rows << ',' << cols << " title "
     << gnuplot_string(figure.title) << "\n";
  for (const Plot& plot : figure.plots) write_plot(gp, figure, plot);
  gp << "unset multiplot\n";
  return gp.str();
}

std::string draw_figure(const Figure& figure) {
  const std::string script = gnuplot_script(figure);
  const double seconds = gnuplot_timeout_seconds();
  const ProcessOutput p = run_process({"gnuplot"}, script, seconds);
  const std::string who = "gnuplot failed to draw '" + figure.file + "': ";
  if (p.timed_out)
    throw std::runtime_error(who + "it ran past " + format_number(seconds) +
                             " s and was stopped (TVSOLVE_GNUPLOT_TIMEOUT sets the limit)");
  if (!p.started)
    throw std::runtime_error(who + "cannot run gnuplot (" + std::strerror(p.spawn_error) +
                             "; apt-get install gnuplot-nox)");
  if (p.exit_status != 0) throw std::runtime_error(who + first_complaint(p.err));
  const bool image = is_svg(figure) ? p.out.find("<svg") != std::string::npos
                                     : p.out.rfind("\x89PNG", 0) == 0;
  if (!image) throw std::runtime_error(who + (is_svg(figure) ? "it wrote no SVG" : "it wrote no PNG"));
  return p.out;
}

}  // namespace tvsolve::report
