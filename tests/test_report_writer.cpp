// The report layer: figures hold their data and are drawn by gnuplot through a
// pipe (no shell, no script or data file), and a report is written whole or
// not at all.
#include "tvsolve/report/gnuplot.hpp"
#include "tvsolve/report/report.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

namespace fs = std::filesystem;
using namespace tvsolve::report;

Figure line_figure(const std::string& file) {
  Figure f;
  f.file = file;
  f.title = "a title with 'quotes', \"double quotes\" and $(touch Y)";
  DataTable t{{"t", "y"}, {}};
  for (int k = 0; k < 50; ++k) t.add_row({0.1 * k, 1.0 + k * k});
  f.data["curve"] = t;
  Plot p;
  p.title = "a plot";
  p.log_y = true;
  p.series = {{"curve", "y = 1 + k²", "1", "2", "", "lines lw 2"},
              {"", "ten", "", "10", "", "lines"}};
  f.plots.push_back(p);
  return f;
}

std::string read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A fresh, empty folder of its own under the system's temporary folder (tests
// run in parallel), and the working directory there, so that a stray file
// would land in it.
struct Sandbox {
  fs::path root;
  fs::path previous = fs::current_path();
  explicit Sandbox(const std::string& name) : root(fs::temp_directory_path() / name) {
    fs::remove_all(root);
    fs::create_directories(root);
    fs::current_path(root);
  }
  ~Sandbox() {
    fs::current_path(previous);
    fs::remove_all(root);
  }
};

}  // namespace

TEST_CASE("a figure's script carries its data inline and names no file", "[report]") {
  const std::string script = gnuplot_script(line_figure("x.png"));
  CHECK_THAT(script,
             Catch::Contains("$D0 << EOD\n0,1\n0.1,2\n") && Catch::Contains("plot $D0 using"));
  CHECK_THAT(script, !Catch::Contains("set output"));
  Figure bad = line_figure("x.png");
  bad.plots[0].series[0].data = "missing";
  CHECK_THROWS_WITH(gnuplot_script(bad), Catch::Contains("table 'missing'"));
  bad.plots.clear();
  CHECK_THROWS_WITH(gnuplot_script(bad), Catch::Contains("nothing to draw"));
}

TEST_CASE("a path like dir/$(touch X) is only a path: no shell ever sees it", "[report][gnuplot]") {
  REQUIRE(gnuplot_available());
  Sandbox box("tvsolve_report_injection");
  const std::string out = "dir/$(touch X)/a'b\"c";
  Report r;
  r.name = "r";
  r.markdown = "# r\n";
  r.csv = "a\n1\n";
  r.figures = {line_figure("fig $(touch Z).png")};
  const auto written = write_report(r, out, true);
  CHECK(written.size() == 3);
  CHECK_FALSE(fs::exists("X"));
  CHECK_FALSE(fs::exists("Y"));
  CHECK_FALSE(fs::exists("Z"));
  CHECK_FALSE(fs::exists(fs::path(out) / "X"));
  CHECK(read(fs::path(out) / "fig $(touch Z).png").rfind("\x89PNG", 0) == 0);
  CHECK(read(fs::path(out) / "r.md") == "# r\n");
  CHECK(read(fs::path(out) / "r.csv") == "a\n1\n");
  CHECK(written_text(r, out, true) == "wrote " + out + "/r.md, r.csv, fig $(touch Z).png");
}

TEST_CASE("a figure gnuplot refuses leaves no file and no folder behind", "[report][gnuplot]") {
  REQUIRE(gnuplot_available());
  Sandbox box("tvsolve_report_refused");
  Report r;
  r.name = "r";
  r.markdown = "# r\n";
  r.csv = "a\n";
  r.figures = {line_figure("good.png"), line_figure("bad.png")};
  r.figures[1].plots[0].series[1].y = "no_such_function(x)";
  CHECK_THROWS_WITH(
      write_report(r, "out", true),
      Catch::Contains("gnuplot failed to draw 'bad.png'") && Catch::Contains("no_such_function"));
  CHECK_FALSE(fs::exists("out"));
  // Without figures nothing is drawn, and the text files are written.
  CHECK(write_report(r, "out", false).size() == 2);
  CHECK(fs::exists("out/r.md"));
  CHECK_FALSE(fs::exists("out/good.png"));
}

TEST_CASE("data tables refuse rows of the wrong size", "[report]") {
  DataTable t{{"a", "b"}, {}};
  t.add_row({1, 2});
  CHECK_THROWS_WITH(t.add_row({1}), Catch::Contains("a row of 1 values for 2 columns"));
}
