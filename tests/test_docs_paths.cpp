// The files the docs name exist: every `path/in/the/repository` quoted in README.md and
// docs/*.md (a folder, a file, or an executable of bench/ or examples/ named without .cpp);
// a placeholder (`<arm>`, `NAME`) or a glob (`*`) is checked up to where it starts.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

namespace fs = std::filesystem;

TEST_CASE("docs: every repository path the docs quote exists", "[docs]") {
  const fs::path root(TVSOLVE_SOURCE_DIR);
  std::vector<fs::path> pages = {root / "README.md"};
  for (const auto& entry : fs::directory_iterator(root / "docs"))
    if (entry.path().extension() == ".md") pages.push_back(entry.path());
  const std::regex quoted(
      "`((?:problems|include|internal|src|scripts|tests|examples|bench|experiments|python|docs|"
      "backends|solvers|models|cmake)/[^`\\s]*)`");
  int checked = 0;
  for (const fs::path& page : pages) {
    std::ifstream in(page);
    int number = 0;
    for (std::string line; std::getline(in, line);) {
      ++number;
      for (std::sregex_iterator m(line.begin(), line.end(), quoted), end; m != end; ++m) {
        std::string path = (*m)[1].str();
        path = path.substr(0, path.find(':'));  // `file.cpp:12`
        // A placeholder or a glob: its folder.
        const std::size_t open = std::min(path.find_first_of("<*{"), path.find("NAME"));
        if (open != std::string::npos) path = path.substr(0, path.rfind('/', open) + 1);
        INFO(page.filename().string() << ":" << number << ": `" << (*m)[1].str() << "`");
        CHECK((fs::exists(root / path) || fs::exists(root / (path + ".cpp"))));
        ++checked;
      }
    }
  }
  CHECK(checked > 100);  // the pattern finds the docs' paths
}
