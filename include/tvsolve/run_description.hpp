// The run description's one field list. Every surface that describes a run — `tvsolve run`'s
// flags, a TOML experiment file, the JSON summary, a checkpoint, Python's tvsolve.run(...) —
// reads and writes an Experiment through these fields and nothing else, each in its own
// syntax for each kind of value. A field added here reaches every surface; a surface that
// skipped one would fail tests/test_run_description.cpp.
#pragma once

#include "tvsolve/experiment.hpp"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace tvsolve {

// The kinds of value a field holds; a surface has one syntax for each.
enum class FieldKind {
  Text,      // one word or path
  Real,      // a finite double
  Count,     // an unsigned 64-bit integer
  Flag,      // true or false
  Reals,     // a list of doubles
  Texts,     // a list of texts (a repeatable flag)
  Settings,  // key → value of one plugin, typed by its schema
};

// What part of the run a field describes. Only the Description defines the computation:
// checkpoints keep it and MPI ranks compare it; outputs say where the results go.
enum class FieldRole { Description, Output };

// The plugin registry a Text field names, or whose schema types a Settings field's values.
enum class PluginKind { None, Problem, Stepper, Backend };
const char* to_string(PluginKind kind);  // "problem", "stepper", "backend"

struct FieldValue {
  std::string text;                // Text
  double real = 0.0;               // Real
  std::uint64_t count = 0;         // Count
  bool flag = false;               // Flag
  std::vector<double> reals;       // Reals
  std::vector<std::string> texts;  // Texts
  Config settings;                 // Settings
};

struct RunField {
  std::string key;  // the TOML/JSON key, the checkpoint record, --KEY, Python's keyword ('-' → '_')
  FieldKind kind;
  FieldRole role;
  PluginKind plugin = PluginKind::None;
  std::string help;
  // False where the field is unset and left out of what a surface writes (no window, no x0,
  // no trace); a field that always has a value is always given.
  std::function<bool(const Experiment&)> given;
  std::function<FieldValue(const Experiment&)> get;
  // Throws std::invalid_argument saying what is wrong with the value (the caller adds where).
  std::function<void(Experiment&, const FieldValue&)> set;
  // A second flag in a namespace (`noise.seed`), for when a plugin has a setting of the key's name.
  std::string long_flag;
};

// The fields in the order surfaces list them.
const std::vector<RunField>& run_fields();
// nullptr when no field has that key.
const RunField* find_run_field(const std::string& key);
// Every field's key, for "did you mean" messages.
std::vector<std::string> run_field_keys();

// The plugin of `kind` that `e` names, and the schema of its settings (std::invalid_argument
// for a name the plugin set lacks).
const std::string& plugin_name(const Experiment& e, PluginKind kind);
const Schema& plugin_schema(const Plugins& plugins, const Experiment& e, PluginKind kind);
// Throws std::invalid_argument, naming the nearest known plugin, unless `plugins` has a plugin
// of `kind` called `name`.
void check_plugin_name(const Plugins& plugins, PluginKind kind, const std::string& name);

// A value as text and back, for the surfaces that carry text (flags, --grid values, Python
// strings): numbers exactly (format_number), lists comma-separated. Texts take one text per
// item; Settings are not carried as one text. Throws std::invalid_argument naming `what` (the
// key when empty).
FieldValue parse_field_text(const RunField& field, const std::vector<std::string>& items,
                            const std::string& what = "");
std::vector<std::string> field_text(const RunField& field, const FieldValue& value);

// The flags of `tvsolve run` that describe `e`: --KEY=VALUE for each given field,
// --set=KIND.KEY=VALUE for each setting; `tvsolve run` reads them back to the same experiment.
std::vector<std::string> command_line_of(const Experiment& e);

// Two values of one field are the same (doubles bit for bit, settings as their texts).
bool same_value(const RunField& field, const FieldValue& a, const FieldValue& b);
// The key of the first field in which `a` and `b` differ, "" when none does: of the
// description alone, or with the outputs too.
std::string first_difference(const Experiment& a, const Experiment& b, bool outputs_too = false);

}  // namespace tvsolve
