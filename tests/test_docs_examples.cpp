// The examples the docs show are the files CI builds and runs: each fenced block after a
// "<!-- PATH -->" line in docs/ must be PATH's text, so that the docs cannot drift from code
// that is compiled and run.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  REQUIRE(in.good());
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The body of the first fenced code block after `marker` in `doc`.
std::string block_after(const std::string& doc, const std::string& marker) {
  const auto at = doc.find(marker);
  if (at == std::string::npos) return "(no marker " + marker + ")";
  const auto open = doc.find("```", at);
  const auto body = doc.find('\n', open) + 1;
  const auto close = doc.find("\n```", body);
  return doc.substr(body, close + 1 - body);
}

}  // namespace

TEST_CASE("the docs show the example programs CI runs, verbatim", "[docs]") {
  const fs::path root(TVSOLVE_SOURCE_DIR);
  for (const auto& [doc, example] : std::initializer_list<std::pair<const char*, const char*>>{
           {"docs/library.md", "examples/consumer/first_run.cpp"},
           {"docs/python.md", "examples/first_run.py"},
           {"docs/extending.md", "tests/docs_settings_example.hpp"}}) {
    INFO(doc << " shows " << example);
    const std::string code = read(root / example);
    CHECK(block_after(read(root / doc), std::string("<!-- ") + example + " -->") == code);
    // "A 20-line example": the whole program, short enough to read at once.
    CHECK(std::count(code.begin(), code.end(), '\n') <= 22);
  }
}

// docs/extending.md walks through examples/plugin/ file by file: every file it shows after a
// marker is the file itself, and every file of the example is shown.
TEST_CASE("docs/extending.md shows each file of the plugin example verbatim", "[docs]") {
  const fs::path root(TVSOLVE_SOURCE_DIR);
  const std::string doc = read(root / "docs/extending.md");
  int shown = 0;
  for (const auto& entry : fs::directory_iterator(root / "examples/plugin")) {
    const std::string example = "examples/plugin/" + entry.path().filename().string();
    INFO("docs/extending.md shows " << example);
    CHECK(block_after(doc, "<!-- " + example + " -->") == read(entry.path()));
    ++shown;
  }
  CHECK(shown == 7);
}
