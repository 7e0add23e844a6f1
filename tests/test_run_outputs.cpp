// `tvsolve run` with a TOML file, --dump, --json and --plot; `tvsolve plot`;
// `tvsolve --version`; the progress bar's line; as a script would use them.
#include "cli_runner.hpp"
#include "temp_files.hpp"

#include "tvsolve/report/progress_bar.hpp"
#include "tvsolve/version.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

namespace {

namespace fs = std::filesystem;
using tvsolve_test::run_cli;

std::string read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// A fresh, empty folder under the temporary directory, of this process alone
// (other checkouts' suites may run at the same time on the same machine).
fs::path scratch(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("tvsolve_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

const char* const kFlags =
    "--problem paper-linear --m 10 --n 11 --stepper mni --theta 0.25 --dt 0.01 --tf 10 "
    "--noise constant:200 --noise uniform:0,2 --seed 7 --window 1,4 ";

}  // namespace

TEST_CASE("tvsolve --version prints the version and the options built in", "[cli][version]") {
  const auto out = run_cli("--version");
  CHECK(out.code == 0);
  CHECK(out.text.rfind(std::string("tvsolve ") + TVSOLVE_VERSION_STRING + "\n", 0) == 0);
  CHECK_THAT(out.text, Catch::Contains("libraries: ") && Catch::Contains("options on: ") &&
                           Catch::Contains("options off: "));
#ifdef TVSOLVE_HAVE_TOML
  CHECK_THAT(out.text, Catch::Contains("options on: ") && Catch::Contains("toml"));
#endif
  // The code generation, as configured (-DTVSOLVE_NATIVE), with the flags it was compiled with.
  const std::string code = TVSOLVE_NATIVE_BUILD ? "\ncode: native (" : "\ncode: portable (";
  CHECK_THAT(out.text, Catch::Contains(code));
  if (TVSOLVE_NATIVE_BUILD) CHECK_THAT(out.text, Catch::Contains("-march=native)"));
  else CHECK_THAT(out.text, !Catch::Contains("-march=native"));
}

#ifdef TVSOLVE_HAVE_TOML
TEST_CASE("a TOML file written by --dump runs to the same trace as its flags", "[cli][toml]") {
  const fs::path dir = scratch("dump");
  const std::string flags = kFlags, d = dir.string() + "/";
  const auto direct = run_cli("run " + flags + "--trace " + d + "flags.csv");
  REQUIRE(direct.code == 0);
  const auto dump = run_cli("run " + flags + "--trace " + d + "file.csv --dump " + d + "run.toml");
  INFO(dump.text);
  REQUIRE(dump.code == 0);
  CHECK_FALSE(fs::exists(d + "file.csv"));  // --dump writes the file and does not run
  const std::string toml = read(d + "run.toml");
  CHECK_THAT(toml, Catch::Contains("problem = \"paper-linear\"") &&
                       Catch::Contains("noise = [\"constant:200\", \"uniform:0,2\"]") &&
                       Catch::Contains("seed = 7") && Catch::Contains("window = [1.0, 4.0]"));
  const auto from_file = run_cli("run " + d + "run.toml");
  INFO(from_file.text);
  CHECK(from_file.code == 0);
  const std::string a = read(d + "flags.csv"), b = read(d + "file.csv");
  CHECK(a.size() > 1000);
  CHECK(a == b);
  fs::remove_all(dir);
}

TEST_CASE("flags given beside a TOML file override its values", "[cli][toml]") {
  const fs::path dir = scratch("override");
  const std::string d = dir.string() + "/";
  std::ofstream(d + "e.toml") << "stepper = \"mni\"\ntf = 10.0\nnoise = [\"constant:200\"]\n"
                              << "trace = \"" << d << "file.csv\"\n[gains]\ntheta = 0.25\n";
  // tf, the gain and the trace file from the flags; the rest from the file.
  const auto out = run_cli("run " + d + "e.toml --tf 2 --theta 0.5 --trace " + d + "flag.csv");
  INFO(out.text);
  CHECK(out.code == 0);
  CHECK_FALSE(fs::exists(d + "file.csv"));
  CHECK(read(d + "flag.csv") == [&] {
    REQUIRE(run_cli(std::string("run --stepper mni --tf 2 --theta 0.5 --noise constant:200 "
                                "--trace ") +
                    d + "ref.csv")
                .code == 0);
    return read(d + "ref.csv");
  }());
  // A setting given twice, in the file and as a flag, is the flag's; a bad file is exit 2.
  std::ofstream(d + "bad.toml") << "stepper = \"mni\"\n[gains]\nthetaa = 0.25\n";
  const auto bad = run_cli("run " + d + "bad.toml");
  CHECK(bad.code == 2);
  CHECK_THAT(bad.text,
             Catch::Contains("bad.toml:3:1: [gains] stepper 'mni' has no setting 'thetaa' "
                             "(did you mean 'theta'?)"));
  fs::remove_all(dir);
}
#endif

TEST_CASE("run --json writes the summary, the parameters and the version", "[cli][json]") {
  const fs::path dir = scratch("json");
  const std::string json = dir.string() + "/s.json";
  const auto out = run_cli(std::string("run ") + kFlags + "--json " + json);
  CHECK(out.code == 0);
  const std::string text = read(json);
  CHECK_THAT(text, Catch::Contains("\"status\": \"completed\"") &&
                       Catch::Contains("\"tvsolve_version\": \"" TVSOLVE_VERSION_STRING "\"") &&
                       Catch::Contains("\"window\": [1, 4]") &&
                       Catch::Contains("\"settings\": {\"m\": 10, \"n\": 11}") &&
                       Catch::Contains("\"gains\": {\"theta\": 0.25}") &&
                       Catch::Contains("\"seed\": 7") && Catch::Contains("\"steps\": 999"));
  // The MSSRE in the JSON is the summary's, to all its digits (python/tests parses the file).
  CHECK_THAT(text, Catch::Contains("\"mssre\": "));
  CHECK(tvsolve_test::temporaries_of(json).empty());
  // A run that diverges still writes its summary, with its status.
  const auto diverged =
      run_cli("run --stepper nri --injection raw --noise linear:1e12,0 --json " + json);
  CHECK(diverged.code == 3);
  CHECK_THAT(read(json),
             Catch::Contains("\"status\": \"diverged\"") && Catch::Contains("\"exit_code\": 3"));
  fs::remove_all(dir);
}

TEST_CASE("run --plot draws PNG and SVG figures and leaves no scratch files", "[cli][plot]") {
  if (std::system("gnuplot --version >/dev/null 2>&1") != 0) {
    WARN("gnuplot cannot be run; skipped");
    return;
  }
  const fs::path dir = scratch("plot");
  const std::string d = dir.string() + "/";
  auto png = run_cli("run --tf 2 --plot " + d + "r.png");
  INFO(png.text);
  CHECK(png.code == 0);
  CHECK(read(d + "r.png").substr(1, 3) == "PNG");
  auto svg = run_cli("run --problem puma560-tricuspid --tf 2 --trace " + d + "t.csv --plot " + d +
                     "p.svg");
  CHECK(svg.code == 0);
  const std::string figure = read(d + "p.svg");
  CHECK(figure.rfind("<?xml", 0) == 0);
  CHECK_THAT(figure, Catch::Contains("desired") && Catch::Contains("actual"));  // the path panel
  // Only the files asked for remain.
  std::vector<std::string> left;
  for (const auto& entry : fs::directory_iterator(dir)) left.push_back(entry.path().filename());
  std::sort(left.begin(), left.end());
  CHECK(left == std::vector<std::string>{"p.svg", "r.png", "t.csv"});
  // Several traces overlaid.
  REQUIRE(run_cli("run --stepper nri --tf 2 --trace " + d + "n.csv").code == 0);
  const auto overlay =
      run_cli("plot " + d + "t.csv " + d + "n.csv --label a --label b --out " + d + "o.svg");
  CHECK(overlay.code == 0);
  CHECK_THAT(read(d + "o.svg"), Catch::Contains(">a<") && Catch::Contains(">b<"));
  CHECK(run_cli("run --plot " + d + "x.jpg").code == 2);
  CHECK(run_cli("plot " + d + "t.csv --label a --label b --out " + d + "o.png").code == 2);
  fs::remove_all(dir);
}

TEST_CASE("a run in a pipe draws no progress bar", "[cli][progress]") {
  const auto out = run_cli("run --tf 20 --dt 0.001");
  CHECK(out.code == 0);
  CHECK(out.text.find('\r') == std::string::npos);
  CHECK(out.text.find("samples/s") == std::string::npos);
}

TEST_CASE("the progress line shows the count, the rate and the time left", "[progress]") {
  using tvsolve::report::progress_line;
  CHECK(progress_line("run", 250, 1000, "samples", 0.5) ==
        "run [#####...............] 250/1000 samples  500 samples/s  ETA 1.5 s");
  CHECK(progress_line("study", 3, 0, "runs", 2.0) == "study 3 runs  1.5 runs/s");
  CHECK(progress_line("b", 10, 10, "runs", 1.0) ==
        "b [####################] 10/10 runs  10 runs/s");
  CHECK(progress_line("b", 1, 100, "runs", 90.0) ==
        "b [....................] 1/100 runs  0.0111 runs/s  ETA 2h28m");
  CHECK(progress_line("b", 1, 100, "runs", 90.0, 10).size() == 10);
  CHECK(progress_line("b", 0, 100, "runs", 0.0) == "b [....................] 0/100 runs");
  tvsolve::report::ProgressBar off("x", 10, "runs", /*enabled=*/false, 0.0);
  off.advance(4);
  CHECK(off.done() == 4);
  CHECK_FALSE(off.enabled());
}

#ifdef TVSOLVE_HAVE_TOML
TEST_CASE("each example experiment file runs and measures what its comment says",
          "[cli][toml][examples]") {
  const fs::path dir = scratch("examples");
  int table1_rows = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(TVSOLVE_SOURCE_DIR) / "examples")) {
    if (entry.path().extension() != ".toml") continue;
    INFO(entry.path());
    const std::string json = (dir / "s.json").string();
    // The outputs go to the scratch folder: the flags override the file's.
    const auto out =
        run_cli("run " + entry.path().string() + " --trace " + (dir / "t.csv").string() +
                " --json " + json + " --plot " + (dir / "f.svg").string());
    INFO(out.text);
    CHECK(out.code == 0);
    const std::string text = read(entry.path());
    const auto at = text.find("we measure ");
    if (at == std::string::npos) continue;
    // "we measure 2.052e-03": the run's MSSRE to those digits.
    const std::string claimed = text.substr(at + 11, 9);
    char ours[32];
    const auto mssre_at = read(json).find("\"mssre\": ");
    REQUIRE(mssre_at != std::string::npos);
    std::snprintf(ours, sizeof ours, "%.3e", std::stod(read(json).substr(mssre_at + 9)));
    CHECK(claimed == ours);
    ++table1_rows;
  }
  CHECK(table1_rows >= 3);
  fs::remove_all(dir);
}
#endif

#ifdef TVSOLVE_HAVE_TOML
namespace {

// The cells of a CSV with a header row: one map per row, by column name.
std::vector<std::map<std::string, std::string>> read_csv(const fs::path& path) {
  std::istringstream in(read(path));
  auto split = [](const std::string& line) {
    std::vector<std::string> cells;
    std::istringstream fields(line);
    for (std::string cell; std::getline(fields, cell, ',');) cells.push_back(cell);
    return cells;
  };
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = split(line);
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = split(line);
    std::map<std::string, std::string> row;
    for (std::size_t i = 0; i < header.size() && i < cells.size(); ++i) row[header[i]] = cells[i];
    rows.push_back(row);
  }
  return rows;
}

// A JSON number or string after "key": in the summary --json writes.
std::string json_field(const std::string& json, const std::string& key) {
  const auto at = json.find("\"" + key + "\": ");
  if (at == std::string::npos) return "";
  std::size_t begin = at + key.size() + 4, end = begin;
  if (json[begin] == '"') return json.substr(begin + 1, json.find('"', begin + 1) - begin - 1);
  while (end < json.size() && json[end] != ',' && json[end] != '\n' && json[end] != '}') ++end;
  return json.substr(begin, end - begin);
}

}  // namespace

TEST_CASE("each reproduction's run files give the reproduction's number for their cell",
          "[cli][toml][examples][reproductions][long]") {
  const fs::path root = fs::path(TVSOLVE_SOURCE_DIR);
  const fs::path dir = scratch("reproductions");
  std::map<std::string, int> checked;  // by reproduction folder
  for (const auto& folder : fs::directory_iterator(root / "examples" / "reproductions")) {
    if (!folder.is_directory()) continue;
    for (const auto& entry : fs::directory_iterator(folder.path())) {
      if (entry.path().extension() != ".toml") continue;
      INFO(entry.path());
      // "# checked against: table1.csv dt=0.01 stepper=mni noise=zero column=mssre_…"
      std::istringstream text(read(entry.path()));
      std::string line, csv, column;
      std::map<std::string, std::string> keys;
      while (std::getline(text, line))
        if (line.rfind("# checked against: ", 0) == 0) {
          std::istringstream words(line.substr(19));
          words >> csv;
          for (std::string word; words >> word;) {
            const auto eq = word.find('=');
            REQUIRE(eq != std::string::npos);
            (word.substr(0, eq) == "column" ? column : keys[word.substr(0, eq)]) =
                word.substr(eq + 1);
          }
        }
      REQUIRE(!csv.empty());
      REQUIRE(!column.empty());
      std::vector<std::map<std::string, std::string>> cells;
      for (const auto& row : read_csv(root / "docs" / "results" / csv)) {
        bool match = true;
        for (const auto& [key, value] : keys)
          match = match && row.count(key) && row.at(key) == value;
        if (match) cells.push_back(row);
      }
      REQUIRE(cells.size() == 1);
      const std::string json = (dir / "s.json").string();
      const auto out = run_cli("run " + entry.path().string() + " --trace " +
                               (dir / "t.csv").string() + " --json " + json);
      INFO(out.text);
      const std::string summary = read(json);
      CHECK(json_field(summary, "status") == cells[0].at("status"));
      if (cells[0].at("status") == "completed") {
        CHECK(out.code == 0);
        // The CSV holds 10 significant digits; the runs are deterministic.
        CHECK(std::stod(json_field(summary, "mssre")) ==
              Approx(std::stod(cells[0].at(column))).epsilon(1e-8));
      }
      ++checked[folder.path().filename().string()];
    }
  }
  // Every reproduction has its files (generate.py writes them).
  for (const char* name : {"table1", "puma560", "panda-clover", "serial-butterfly", "stewart"}) {
    INFO(name);
    CHECK(checked[name] >= 4);
  }
  fs::remove_all(dir);
}
#endif
