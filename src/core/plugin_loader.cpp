// dlopen, the stamp check and the registration into a copy of the set.
#include "tvsolve/plugin_loader.hpp"

#include "tvsolve/plugin.hpp"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <utility>

#include <dlfcn.h>

namespace tvsolve {
namespace {

using RegisterFn = void (*)(Plugins&);

[[noreturn]] void refuse(const std::string& path, const std::string& why) {
  throw std::invalid_argument("plugin '" + path + "' " + why);
}

std::string loader_error() {
  const char* e = dlerror();
  return e ? e : "unknown dlopen error";
}

// The object (the program, a shared library, Python's extension module) that
// holds this code, made global: a plugin's references to tvsolve resolve to
// it. A program links its shared libraries globally already; Python opens its
// modules locally, and a module that holds the static layers would be out of
// a plugin's reach without this.
void make_this_tvsolve_global() {
  static const char anchor = 0;
  Dl_info info;
  if (dladdr(&anchor, &info) != 0 && info.dli_fname != nullptr)
    dlopen(info.dli_fname, RTLD_NOW | RTLD_NOLOAD | RTLD_GLOBAL);  // a handle kept: never closed
}

// The version the plugin open at `handle` was built against, read without
// running its code; "" when it has no stamp.
std::string stamped_version(void* handle) {
  const void* version = dlsym(handle, "tvsolve_plugin_version");
  return version ? std::string(static_cast<const char*>(version)) : std::string();
}

}  // namespace

void load_plugin(Plugins& plugins, const std::string& path) {
  std::error_code error;
  const std::filesystem::path canonical = std::filesystem::canonical(path, error);
  if (error) refuse(path, "cannot be read: " + error.message());
  if (!std::filesystem::is_regular_file(canonical, error)) refuse(path, "is not a file");
  const std::string file = canonical.string();
  if (std::find(plugins.files.begin(), plugins.files.end(), file) != plugins.files.end()) return;
  const std::string ours = std::string("this is tvsolve ") + kVersion;

  make_this_tvsolve_global();
  // RTLD_NOW: a symbol the program lacks is an error now, not a crash at its first call.
  void* handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const std::string why = loader_error();
    // Its stamp, if it can be read at all without the symbols it lacks.
    void* lazy = dlopen(file.c_str(), RTLD_LAZY | RTLD_LOCAL);
    const std::string version = lazy ? stamped_version(lazy) : "";
    if (!version.empty() && version != kVersion)
      refuse(path, "was built against tvsolve " + version + "; " + ours +
                       ": rebuild it against " + kVersion);
    refuse(path, "cannot be loaded (" + ours + "): " + why);
  }
  const std::string version = stamped_version(handle);
  const void* layout = dlsym(handle, "tvsolve_plugin_layout");
  const void* entry = dlsym(handle, "tvsolve_plugin_register");
  if (version.empty() || layout == nullptr || entry == nullptr)
    refuse(path, "is not a tvsolve plugin: it has no TVSOLVE_PLUGIN (tvsolve/plugin.hpp; " + ours +
                     ")");
  if (version != kVersion)
    refuse(path, "was built against tvsolve " + version + "; " + ours + ": rebuild it against " +
                     kVersion);
  if (*static_cast<const unsigned long*>(layout) != plugin_layout())
    refuse(path, "was built against tvsolve " + version + " with another C++ ABI or other "
                     "headers (layout " + std::to_string(*static_cast<const unsigned long*>(layout)) +
                     ", this program's " + std::to_string(plugin_layout()) +
                     "): rebuild it against this tvsolve");
  // The file is never closed: the entries it registers run its code.
  Plugins grown = plugins;
  try {
    RegisterFn register_into = nullptr;  // dlsym's object pointer as the function it is
    std::memcpy(&register_into, &entry, sizeof register_into);
    register_into(grown);
  } catch (const std::logic_error& e) {  // Registry::add: a name the set has
    refuse(path, std::string("cannot register: ") + e.what() +
                     " (built in, or by a plugin loaded before)");
  } catch (const std::exception& e) {
    refuse(path, std::string("failed to register: ") + e.what());
  } catch (...) {
    refuse(path, "failed to register: it threw something that is not a std::exception");
  }
  grown.files.push_back(file);
  plugins = std::move(grown);
}

std::vector<std::string> plugin_path_files(const std::string& value) {
  std::vector<std::string> files;
  std::size_t start = 0;
  while (start <= value.size()) {
    const std::size_t colon = std::min(value.find(':', start), value.size());
    if (colon > start) files.push_back(value.substr(start, colon - start));
    start = colon + 1;
  }
  return files;
}

std::vector<std::string> environment_plugin_files() {
  const char* value = std::getenv("TVSOLVE_PLUGIN_PATH");
  return value ? plugin_path_files(value) : std::vector<std::string>{};
}

std::vector<std::string> plugin_arguments(int argc, const char* const* argv) {
  std::vector<std::string> files;
  const std::string option = "--plugin", joined = "--plugin=";
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == option && i + 1 < argc)
      files.push_back(argv[++i]);
    else if (arg.compare(0, joined.size(), joined) == 0)
      files.push_back(arg.substr(joined.size()));
  }
  return files;
}

void load_missing_plugins(Plugins& plugins, const std::vector<std::string>& files) {
  for (const std::string& file : files) {
    std::error_code error;
    const std::string canonical = std::filesystem::weakly_canonical(file, error).string();
    if (std::find(plugins.files.begin(), plugins.files.end(), error ? file : canonical) ==
        plugins.files.end())
      load_plugin(plugins, file);
  }
}

}  // namespace tvsolve
