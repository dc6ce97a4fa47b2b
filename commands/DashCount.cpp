#include "commands/DashCount.h"

#include <regex>

namespace mvcs::commands {

Args expand_dash_counts(const Args& given, std::vector<std::string>& words, std::vector<char*>& argv) {
  static const std::regex count("-[0-9]+");
  words.clear();
  for (int i = 0; i < given.argc; ++i) {
    std::string arg = given.argv[i];
    if (i && std::regex_match(arg, count)) {
      words.push_back("-n");
      words.push_back(arg.substr(1));
    } else {
      words.push_back(arg);
    }
  }
  argv.clear();
  for (auto& w : words) argv.push_back(w.data());
  Args a{int(argv.size()), argv.data(), given.after_dashdash};
  a.describe = given.describe;  // help --man and completion read the options, run nothing
  return a;
}

}  // namespace mvcs::commands
