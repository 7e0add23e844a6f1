// The second round of hostile input (issue 23), through the tool as a hostile user would
// give it: text that would be gnuplot commands, control bytes that would rewrite the error
// line, inputs that never end, paths a TOML file cannot hold, counts past what holds them,
// forged checkpoints, a gnuplot that hangs. Each: its exit code, its one line, no file left.
#include "cli_process.hpp"

#include "tvsolve/builtin.hpp"
#include "tvsolve/printable.hpp"
#include "tvsolve/report/gnuplot.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sys/stat.h>

namespace {

using tvsolve_test::read_text;
using tvsolve_test::run_cli_process;
using tvsolve_test::ScratchFolder;

void write(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

std::size_t lines(const std::string& text) {
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

// A trace of a short run, for `tvsolve plot`.
std::string make_trace(const ScratchFolder& dir) {
  const std::string trace = dir / "G.csv";
  REQUIRE(run_cli_process({"run", "--tf", "1", "--trace", trace}, dir / "log.txt").code == 0);
  return trace;
}

// The same FNV-1a hash the checkpoint's last line holds, to forge one that passes it.
std::string with_end_line(const std::string& body) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : body) h = (h ^ c) * 0x100000001b3ULL;
  char text[32];
  std::snprintf(text, sizeof text, "end %016llx\n", static_cast<unsigned long long>(h));
  return body + text;
}

// The checkpoint at `path` with the value of record `key` replaced, its hash made anew.
std::string forged(const std::string& path, const std::string& key, const std::string& value) {
  std::string text = read_text(path);
  text.erase(text.rfind("end "));
  const std::size_t at = text.find("\n" + key + " ");
  REQUIRE(at != std::string::npos);
  const std::size_t end = text.find('\n', at + 1);
  text.replace(at + 1, end - at - 1, key + " " + value);
  return with_end_line(text);
}

// Sets an environment variable for the life of the value (the tool's children inherit it).
class ScopedEnvironment {
 public:
  ScopedEnvironment(std::string name, const std::string& value) : name_(std::move(name)) {
    if (const char* old = std::getenv(name_.c_str())) old_ = old, had_ = true;
    ::setenv(name_.c_str(), value.c_str(), 1);
  }
  ~ScopedEnvironment() {
    if (had_) ::setenv(name_.c_str(), old_.c_str(), 1);
    else ::unsetenv(name_.c_str());
  }

 private:
  std::string name_, old_;
  bool had_ = false;
};

}  // namespace

TEST_CASE("hostile: a trace file name cannot inject gnuplot commands", "[cli][hostile]") {
  if (!tvsolve::report::gnuplot_available()) {
    WARN("gnuplot is not installed: nothing to inject into");
    return;
  }
  ScratchFolder dir;
  const std::string trace = make_trace(dir);
  // The reproduction: f="$(printf 'x\nsystem "touch PWNED"\n#.csv')"; cp G "$f";
  // tvsolve plot "$f" --out p.png. gnuplot would run `touch PWNED` in the tool's folder,
  // which is this test's.
  const std::string name = "x\nsystem \"touch PWNED\"\n#.csv";
  std::filesystem::remove("PWNED");
  std::filesystem::copy_file(trace, dir / name);
  const auto plotted = run_cli_process({"plot", dir / name, "--out", dir / "p.png"}, dir / "o.txt");
  INFO(plotted.text);
  CHECK(plotted.code == 0);
  CHECK_FALSE(std::filesystem::exists("PWNED"));
  std::filesystem::remove("PWNED");
  CHECK(std::filesystem::exists(dir / "p.png"));
  // A title and a label with quotes, backquotes, a macro and a carriage return: still data.
  const auto titled =
      run_cli_process({"plot", trace, "--out", dir / "q.svg", "--title",
                       "a'b`touch " + (dir / "PWNED2") + "`@x\r\nsystem 'touch " +
                           (dir / "PWNED3") + "'",
                       "--label", "l'\n!touch " + (dir / "PWNED4")},
                      dir / "o.txt");
  INFO(titled.text);
  CHECK(titled.code == 0);
  for (const char* pwned : {"PWNED2", "PWNED3", "PWNED4"})
    CHECK_FALSE(std::filesystem::exists(dir / pwned));
}

TEST_CASE("hostile: gnuplot_string is one literal that cannot end early", "[report][hostile]") {
  using tvsolve::report::gnuplot_string;
  CHECK(gnuplot_string("it's") == "'it''s'");
  CHECK(gnuplot_string("a\nb") == "'a\\nb'");
  CHECK(gnuplot_string(std::string("a\0b", 3)) == "'a\\x00b'");
  CHECK(gnuplot_string("\r\x1b[2K\x7f") == "'\\r\\x1b[2K\\x7f'");
  CHECK(gnuplot_string("\xff") == "'\\xff'");
  CHECK(gnuplot_string("mni \xce\xb8") == "'mni \xce\xb8'");  // θ stays θ
}

TEST_CASE("hostile: a figure's program text refuses what would end its command",
          "[report][hostile]") {
  using namespace tvsolve::report;
  Figure figure = make_figure("f.png", "t", "", 1, 100, 100);
  figure.data["d"].columns = {"a", "b"};
  figure.data["d"].add_row({1.0, 2.0});
  Plot plot;
  plot.series.push_back({"d", "s", "1", "2", "", "lines\nsystem 'touch x'"});
  figure.plots = {plot};
  CHECK_THROWS_WITH(gnuplot_script(figure), Catch::Contains("not plain gnuplot program text"));
  figure.plots[0].series[0].style = "lines";
  figure.plots[0].key = "top; system('id')";
  CHECK_THROWS_WITH(gnuplot_script(figure), Catch::Contains("the key"));
  // An odd quote would leave the title's literal outside its quotes.
  figure.plots[0].key = "top";
  figure.plots[0].series[0].style = "lines lc rgb '#d62728";
  CHECK_THROWS_WITH(gnuplot_script(figure), Catch::Contains("the style"));
  figure.plots[0].series[0].style = "lines lc rgb '#d62728'";
  CHECK_NOTHROW(gnuplot_script(figure));
}

TEST_CASE("hostile: control bytes in an error line are escaped, a long one is cut",
          "[cli][hostile]") {
  ScratchFolder dir;
  // The reproduction: the name would return the cursor and print a success.
  const auto f = run_cli_process({"run", "--problem", "x\rtvsolve: completed\x1b[2K\xe2\x80\xae"},
                                 dir / "o.txt");
  CHECK(f.code == 2);
  CHECK_THAT(f.text, Catch::StartsWith("tvsolve: error: unknown problem 'x\\rtvsolve: "
                                       "completed\\x1b[2K\\u{202e}'"));
  CHECK(lines(f.text) == 1);
  CHECK(f.text.find('\r') == std::string::npos);
  CHECK(f.text.find('\x1b') == std::string::npos);
  // A 1 MB name in an experiment file: the line keeps its start and its end, not the middle.
  write(dir / "e.toml", "problem = \"" + std::string(1 << 20, 'a') + "\"\n");
  const auto g = run_cli_process({"run", dir / "e.toml"}, dir / "o.txt");
  CHECK(g.code == 2);
  CHECK(lines(g.text) == 1);
  CHECK(g.text.size() < 2 * tvsolve::kMessageBytes);
  CHECK_THAT(g.text, Catch::Contains("bytes left out]") && Catch::Contains("(known: "));
}

TEST_CASE("hostile: printable escapes every control and invalid byte, keeps the rest",
          "[core][hostile]") {
  using tvsolve::printable;
  CHECK(printable("plain text, 2·θ") == "plain text, 2·θ");
  CHECK(printable("a\tb\nc") == "a\\tb\\nc");
  CHECK(printable("\xc2\x85") == "\\u{0085}");       // NEL, a C1 control
  CHECK(printable("\xc0\xaf") == "\\xc0\\xaf");      // overlong '/'
  CHECK(printable("\xed\xa0\x80") == "\\xed\\xa0\\x80");  // a surrogate
  CHECK(printable("\xe2\x80\x8b") == "\\u{200b}");   // zero width space
  CHECK(tvsolve::valid_utf8("θ"));
  CHECK_FALSE(tvsolve::valid_utf8("a\xff"));
  const std::string cut = tvsolve::message_line(std::string(5000, 'x') + "END", 100);
  CHECK(cut.size() < 200);
  CHECK_THAT(cut, Catch::EndsWith("END") && Catch::Contains("[4903 bytes left out]"));
  // Not cut inside a character: 2-byte θ throughout.
  std::string thetas;
  for (int i = 0; i < 300; ++i) thetas += "θ";
  CHECK(tvsolve::valid_utf8(tvsolve::message_line(thetas, 101)));
}

TEST_CASE("hostile: an input that is not a regular file is refused before it is read",
          "[cli][hostile]") {
  ScratchFolder dir;
  REQUIRE(::mkfifo((dir / "fifo").c_str(), 0600) == 0);
  for (const auto& [args, message] :
       std::vector<std::pair<std::vector<std::string>, std::string>>{
           {{"run", "/dev/zero"}, "cannot read experiment file '/dev/zero': it is a device"},
           {{"run", dir / "fifo"}, "it is a FIFO"},
           {{"run", "--resume", "/dev/zero"}, "cannot read checkpoint '/dev/zero': it is a device"},
           {{"plot", "/dev/zero", "--out", dir / "p.png"}, "cannot read trace '/dev/zero'"},
           {{"plot", dir / "fifo", "--out", dir / "p.png"}, "it is a FIFO"}}) {
    const auto f = run_cli_process(args, dir / "o.txt");
    INFO(args[0] << " " << args[1] << ": " << f.text);
    CHECK(f.code == 2);
    CHECK_THAT(f.text, Catch::StartsWith("tvsolve: error: ") && Catch::Contains(message));
    CHECK(lines(f.text) == 1);
  }
  CHECK_FALSE(std::filesystem::exists(dir / "p.png"));
}

TEST_CASE("hostile: a path that is not UTF-8 is refused up front, not dumped unreadable",
          "[cli][hostile]") {
  ScratchFolder dir;
  // The reproduction: T run --tf .5 --trace $'a\xffb.csv' --dump e.toml; T run e.toml
  const auto f = run_cli_process(
      {"run", "--tf", ".5", "--trace", dir / "a\xff" "b.csv", "--dump", dir / "e.toml"},
      dir / "o.txt");
  CHECK(f.code == 2);
  CHECK_THAT(f.text, Catch::StartsWith("tvsolve: error: --trace: '") &&
                         Catch::Contains("a\\xffb.csv' is not valid UTF-8"));
  CHECK(lines(f.text) == 1);
  CHECK_FALSE(std::filesystem::exists(dir / "e.toml"));
  CHECK_FALSE(std::filesystem::exists(dir / "a\xff" "b.csv"));
  const auto s = run_cli_process({"run", "--tf", ".5", "--set", "kind=\xfe"}, dir / "o.txt");
  CHECK(s.code == 2);
  CHECK_THAT(s.text, Catch::Contains("is not valid UTF-8"));
  // A UTF-8 path dumps and runs.
  const std::string trace = dir / "tr\xc3\xa4" "ce.csv";
  REQUIRE(run_cli_process({"run", "--tf", ".5", "--trace", trace, "--dump", dir / "e.toml"},
                          dir / "o.txt").code == 0);
  CHECK(run_cli_process({"run", dir / "e.toml"}, dir / "o.txt").code == 0);
  CHECK(std::filesystem::exists(trace));
}

TEST_CASE("hostile: a count past what holds it is refused, never clamped", "[cli][hostile]") {
  ScratchFolder dir;
  for (const auto& [args, message] :
       std::vector<std::pair<std::vector<std::string>, std::string>>{
           {{"run", "--tf", "1", "--checkpoint", dir / "c", "--checkpoint-every",
             "99999999999999999999"},
            "--checkpoint-every: '99999999999999999999' is more than 9223372036854775807"},
           {{"run", "--tf", "1", "--checkpoint", dir / "c", "--checkpoint-every", "-1"},
            "'-1' is not a count"},
           {{"run", "--seed", "18446744073709551616"},
            "'18446744073709551616' is more than 18446744073709551615"},
           {{"run", "--seed", "0x10"}, "'0x10' is not a count"},
           {{"batch", "--tf", "1", "--runs", "9223372036854775808"}, "is more than"},
           {{"batch", "--tf", "1", "--threads", "4294967296"}, "is more than 2147483647"},
           {{"study", "order", "--count", "2.5", "--no-plots"}, "'2.5' is not an integer"}}) {
    const auto f = run_cli_process(args, dir / "o.txt");
    INFO(f.text);
    CHECK(f.code == 2);
    CHECK_THAT(f.text, Catch::StartsWith("tvsolve: error: ") && Catch::Contains(message));
    CHECK(lines(f.text) == 1);
  }
  CHECK_FALSE(std::filesystem::exists(dir / "c"));
  // "010" is ten, not CLI11's octal eight: the one parser reads the flag.
  const auto ten = run_cli_process({"run", "--tf", "1", "--checkpoint", dir / "c",
                                    "--checkpoint-every", "010"}, dir / "o.txt");
  CHECK(ten.code == 0);
  CHECK_THAT(read_text(dir / "c"), Catch::Contains("\nevery 10\n"));
}

TEST_CASE("hostile: a forged checkpoint's counts are refused by range, before the trace",
          "[cli][hostile][checkpoint]") {
  ScratchFolder dir;
  REQUIRE(run_cli_process({"run", "--tf", "1", "--checkpoint", dir / "c", "--checkpoint-every",
                           "10"}, dir / "o.txt").code == 0);
  for (const auto& [value, message] : std::vector<std::pair<std::string, std::string>>{
           {"999999999999", "continues at sample 999999999999, outside the run's 100 samples"},
           {"99999999999999999999", "'99999999999999999999' is more than 9223372036854775807"},
           {"-5", "'-5' is not a count"}}) {
    write(dir / "f", forged(dir / "c", "next-sample", value));
    const auto f = run_cli_process({"run", "--resume", dir / "f", "--trace", dir / "t.csv"},
                                   dir / "o.txt");
    INFO(f.text);
    CHECK(f.code == 2);
    CHECK_THAT(f.text, Catch::StartsWith("tvsolve: error: checkpoint '") &&
                           Catch::Contains(message));
    CHECK_THAT(f.text, !Catch::Contains("finite count"));
    CHECK(lines(f.text) == 1);
    CHECK_FALSE(std::filesystem::exists(dir / "t.csv"));
  }
}

#ifdef TVSOLVE_HAVE_SUITESPARSE
TEST_CASE("hostile: cg's max_iterations bounds a solve, its lagged retry included",
          "[cli][hostile]") {
  ScratchFolder dir;
  // The reproduction reported "at most 2" iterations for max_iterations = 1.
  const auto f = run_cli_process({"run", "--tf", "1", "--backend", "cg", "--set",
                                  "max_iterations=3", "--set", "preconditioner=lagged"},
                                 dir / "o.txt");
  INFO(f.text);
  CHECK_THAT(f.text, !Catch::Contains("at most 4") && !Catch::Contains("at most 5") &&
                         !Catch::Contains("at most 6"));
  const auto one = run_cli_process({"run", "--tf", "1", "--backend", "cg", "--set",
                                    "max_iterations=1", "--set", "preconditioner=lagged"},
                                   dir / "o.txt");
  INFO(one.text);
  CHECK_THAT(one.text, !Catch::Contains("at most 2"));
}
#endif

TEST_CASE("hostile: tune is held to the work budget of batch and study", "[cli][hostile]") {
  ScratchFolder dir;
  const auto f = run_cli_process({"tune", "--dt", ".0001", "--tf", "10000", "--max-evaluations",
                                  "1000000", "--json", dir / "t.json"},
                                 dir / "o.txt");
  INFO(f.text);
  if (f.text.find("without NLopt") != std::string::npos) {
    WARN("built without NLopt");
    return;
  }
  CHECK(f.code == 2);
  CHECK_THAT(f.text, Catch::StartsWith("tvsolve: error: tune (1000001 evaluations at most) "
                                       "asks for 1.00000100000e+14 samples") ||
                         Catch::Contains("samples ("));
  CHECK_THAT(f.text, Catch::Contains("more than the limit of"));
  CHECK(lines(f.text) == 1);
  CHECK_FALSE(std::filesystem::exists(dir / "t.json"));
}

TEST_CASE("hostile: a gnuplot that hangs is stopped past its timeout", "[cli][hostile]") {
  ScratchFolder dir;
  const std::string trace = make_trace(dir);
  // A gnuplot that answers --version and then never draws.
  std::filesystem::create_directory(dir / "bin");
  write(dir / "bin/gnuplot",
        "#!/bin/sh\nif [ \"$1\" = --version ]; then echo 'gnuplot 5.4'; exit 0; fi\n"
        "exec sleep 1000\n");
  std::filesystem::permissions(dir / "bin/gnuplot", std::filesystem::perms::owner_all);
  const ScopedEnvironment path("PATH", dir / "bin" + (":" + std::string(std::getenv("PATH"))));
  const ScopedEnvironment timeout("TVSOLVE_GNUPLOT_TIMEOUT", "0.5");
  const auto f = run_cli_process({"plot", trace, "--out", dir / "p.png"}, dir / "o.txt");
  CHECK(f.code == 2);
  CHECK_THAT(f.text, Catch::Equals("tvsolve: error: gnuplot failed to draw '" + (dir / "p.png") +
                                   "': it ran past 0.5 s and was stopped "
                                   "(TVSOLVE_GNUPLOT_TIMEOUT sets the limit)\n"));
  CHECK_FALSE(std::filesystem::exists(dir / "p.png"));
  const auto run = run_cli_process({"run", "--tf", "1", "--plot", dir / "r.png"}, dir / "o.txt");
  CHECK(run.code != 0);
  CHECK_THAT(run.text, Catch::Contains("it ran past 0.5 s"));
  CHECK_FALSE(std::filesystem::exists(dir / "r.png"));
  const ScopedEnvironment bad("TVSOLVE_GNUPLOT_TIMEOUT", "-1");
  const auto refused = run_cli_process({"plot", trace, "--out", dir / "p.png"}, dir / "o.txt");
  CHECK(refused.code == 2);
  CHECK_THAT(refused.text, Catch::Contains("TVSOLVE_GNUPLOT_TIMEOUT = -1 must be"));
}
