#include "commands/DashCount.h"

#include <regex>

namespace mvcs::commands {

DashCountArgs::DashCountArgs(const Args& given) : args_(given) {
  static const std::regex count("-[0-9]+");
  for (int i = 0; i < given.argc; ++i) {
    std::string arg = given.argv[i];
    if (i && std::regex_match(arg, count)) {
      words_.push_back("-n");
      words_.push_back(arg.substr(1));
    } else {
      words_.push_back(arg);
    }
  }
  for (auto& w : words_) argv_.push_back(w.data());
  args_.argc = int(argv_.size());
  args_.argv = argv_.data();  // describe (help --man, completion) and after_dashdash stay
}

}  // namespace mvcs::commands
