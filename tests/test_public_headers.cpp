// The installed API is include/tvsolve/ and nothing else: an installed header that included one
// of internal/tvsolve/ (never installed) would compile in the tree and fail in every program
// outside it. scripts/consumer.sh builds against a real install; this finds the same defect
// here, in the suite, and names the header.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <string>

namespace fs = std::filesystem;

namespace {

const fs::path kSource = TVSOLVE_SOURCE_DIR;

// Paths relative to `root` of every header under root/tvsolve.
std::set<std::string> headers_under(const fs::path& root) {
  std::set<std::string> found;
  for (const auto& entry : fs::recursive_directory_iterator(root / "tvsolve"))
    if (entry.is_regular_file() && entry.path().extension() == ".hpp")
      found.insert(fs::relative(entry.path(), root).generic_string());
  return found;
}

}  // namespace

TEST_CASE("public headers: an installed header includes only installed headers", "[api]") {
  const auto public_headers = headers_under(kSource / "include");
  const auto internal_headers = headers_under(kSource / "internal");
  REQUIRE(public_headers.count("tvsolve/tvsolve.hpp") == 1);
  REQUIRE(!internal_headers.empty());
  const std::regex include_line(R"re(^\s*#\s*include\s*[<"](tvsolve/[^>"]+)[>"])re");
  for (const auto& header : public_headers) {
    std::ifstream in(kSource / "include" / header);
    std::string line;
    while (std::getline(in, line)) {
      std::smatch m;
      if (!std::regex_search(line, m, include_line)) continue;
      const std::string named = m[1];
      INFO(header << " includes " << named);
      // version.hpp is generated into the build tree and installed beside the others.
      CHECK((public_headers.count(named) == 1 || named == "tvsolve/version.hpp"));
      CHECK(internal_headers.count(named) == 0);
    }
  }
}

TEST_CASE("public headers: no header is both public and internal", "[api]") {
  const auto public_headers = headers_under(kSource / "include");
  for (const auto& header : headers_under(kSource / "internal")) {
    INFO(header);
    CHECK(public_headers.count(header) == 0);
  }
}
