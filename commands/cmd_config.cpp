#include <iostream>

#include "commands/Commands.h"
#include "commands/Identity.h"
#include "commands/UserPaths.h"
#include "vcs/base/Error.h"

namespace mvcs::commands {

int cmd_config(Args& a) {
  CLI::App app{"Get or set an option: `config KEY` prints it, `config KEY VALUE` sets it.", "config"};
  std::string key, value;
  bool quiet = false, global = false, local = false, list = false, unset = false, get = false;
  app.add_option("key", key, "section.name, e.g. user.name");
  app.add_option("value", value, "New value");
  app.add_flag("--global", global, "Use the global file ($MVCS_CONFIG_GLOBAL or ~/.mvcsconfig)");
  app.add_flag("--local", local, "Use only the repository's file (.mvcs/config)");
  app.add_flag("--get", get, "Print the value of KEY (the default with one argument)");
  app.add_flag("-l,--list", list, "List every option");
  app.add_flag("--unset", unset, "Remove the option");
  add_quiet(app, quiet);
  return run_command(app, a, [&] {
    std::optional<vcs::Repository> repo;
    if (!global) repo.emplace(open_here_any());
    vcs::Config config = global ? global_config() : repo->config();
    if (global && local) throw vcs::Error(vcs::ErrorCode::BadInput, "choose one of --global and --local");
    if (get && (unset || app.count("value"))) throw vcs::Error(vcs::ErrorCode::BadInput, "--get takes only a key");
    if (list) {
      if (!global && !local) {
        vcs::Config outer = global_config();
        for (const auto& [k, v] : outer.entries()) std::cout << k << "=" << v << "\n";
      }
      for (const auto& [k, v] : config.entries()) std::cout << k << "=" << v << "\n";
      return kOk;
    }
    if (key.empty()) throw vcs::Error(vcs::ErrorCode::BadInput, "config needs a key (or --list)");
    if (!vcs::Config::valid_key(key)) throw vcs::Error(vcs::ErrorCode::BadInput, "invalid key '" + key + "'");
    if (key == "core.formatversion" && (app.count("value") || unset))
      throw vcs::Error(vcs::ErrorCode::Refused, "core.formatversion is managed by mvcs");
    if (unset) {
      if (!config.unset(key)) return kNo;
      config.save();
      return kOk;
    }
    if (!app.count("value")) {
      auto v = config.get(key);
      if (!v && !global && !local) v = global_config().get(key);
      if (!v) return kNo;
      std::cout << *v << "\n";
      return kOk;
    }
    config.set(key, value);
    config.save();
    return kOk;
  });
}

}  // namespace mvcs::commands
