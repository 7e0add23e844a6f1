// What `tvsolve --help` says besides the flags: the examples of each command and the table of
// exit codes (tvsolve::exit_codes()), and the formatter that prints the flags without CLI11's
// type names (`TEXT:NUMBER`, `UINT:UINT64`, `--no-plots{false}`). tests/test_cli_help.cpp runs
// every example shown and compares the table with docs/cli.md's.
#pragma once

#include <string>
#include <vector>

namespace tvsolve::report {

// The examples of the command at `path` ("" the tool, "run", "study order", "reproduce table1"),
// in the order shown, each a command line that starts `tvsolve ` and runs from an empty folder
// after the ones before it; none for a command without any.
std::vector<std::string> help_examples(const std::string& path);
// "Examples:" and "Exit codes:" with their lines, the footer of the command at `path`.
std::string help_footer(const std::string& path);
// The exit codes as a Markdown table (docs/cli.md holds it between its markers).
std::string exit_codes_markdown();
// A CLI11 type name as the help shows it: our own names (PATH, FILE, NUMBER, COUNT) kept,
// CLI11's machine types (TEXT, INT, UINT, FLOAT, UINT64, ...) read as VALUE; the part after a
// ':' is the more telling one ("TEXT:NUMBER" → NUMBER); none (a flag's) stays none.
std::string help_type_name(const std::string& cli11_type_name);

}  // namespace tvsolve::report

// The formatter itself, for a program that has CLI11 (the tool's main includes this after it).
#ifdef CLI11_VERSION
namespace tvsolve::report {

class HelpFormatter : public CLI::Formatter {
 public:
  std::string make_option_name(const CLI::Option* opt, bool positional) const override {
    std::string name = CLI::Formatter::make_option_name(opt, positional);
    for (std::size_t open; (open = name.find('{')) != std::string::npos;)  // `--no-x{false}`
      name.erase(open, name.find('}', open) - open + 1);
    return name;
  }
  std::string make_option_opts(const CLI::Option* opt) const override {
    const std::string type = help_type_name(opt->get_type_name());
    if (opt->get_type_size() == 0 || opt->get_positional() || type.empty()) return "";
    std::string opts = " " + type;
    if (opt->get_expected_max() == CLI::detail::expected_max_vector_size) opts += " ...";
    return opts + (opt->get_required() ? " (required)" : "");
  }
  std::string make_option_desc(const CLI::Option* opt) const override {
    const std::string d = opt->get_default_str();
    return opt->get_description() + (d.empty() || opt->get_type_size() == 0 ? "" : " (default " + d + ")");
  }
  std::string make_footer(const CLI::App* app) const override {
    std::string path;
    for (const CLI::App* a = app; a && a->get_parent(); a = a->get_parent())
      path = a->get_name() + (path.empty() ? "" : " " + path);
    return help_footer(path);
  }
};

}  // namespace tvsolve::report
#endif
