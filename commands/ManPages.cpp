#include "commands/ManPages.h"

#include <cctype>
#include <sstream>

#include "vcs/base/AtomicFile.h"

namespace mvcs::commands {
namespace {

// Text as roff shows it literally: backslashes escaped, '-' as a minus sign (so options
// copy and paste), and a line that would start with a control character guarded.
std::string roff(const std::string& text) {
  std::string out;
  bool line_start = true;
  for (char c : text) {
    if (line_start && (c == '.' || c == '\'')) out += "\\&";
    if (c == '\\') out += "\\e";
    else if (c == '-') out += "\\-";
    else out += c;
    line_start = c == '\n';
  }
  return out;
}

std::string option_label(const CLI::Option& o) {
  if (o.get_positional() && !o.nonpositional()) return o.get_name(true);
  std::string label;
  for (const auto& s : o.get_snames()) label += (label.empty() ? "-" : ", -") + s;
  for (const auto& l : o.get_lnames()) label += (label.empty() ? "--" : ", --") + l;
  if (o.get_type_size() != 0) label += " " + (o.get_option_text().empty() ? o.get_type_name() : o.get_option_text());
  return label;
}

std::string header(const std::string& title) {
  return ".TH " + title + " 1 \"\" \"mvcs 0.1.0\" \"mvcs Manual\"\n";
}

}  // namespace

std::string man_page(const CommandInfo& command, CLI::App& app) {
  std::string page_name = std::string("mvcs-") + command.name;
  std::ostringstream s;
  std::string upper;
  for (char c : page_name) upper += char(std::toupper(static_cast<unsigned char>(c)));
  s << header(upper);
  s << ".SH NAME\n" << roff(page_name) << " \\- " << roff(command.summary) << "\n";
  std::string usage = CLI::Formatter().make_usage(&app, app.get_name());
  if (auto colon = usage.find(':'); colon != std::string::npos) usage = usage.substr(colon + 1);
  while (!usage.empty() && (usage.front() == ' ')) usage.erase(0, 1);
  while (!usage.empty() && (usage.back() == '\n' || usage.back() == ' ')) usage.pop_back();
  s << ".SH SYNOPSIS\n.nf\n" << roff(usage) << "\n.fi\n";
  // Prose is filled to the reader's width; indented lines (usage examples) stay as they are.
  s << ".SH DESCRIPTION\n";
  std::istringstream description(app.get_description());
  for (std::string line; std::getline(description, line);)
    s << (line.rfind("  ", 0) == 0 ? ".nf\n" + roff(line) + "\n.fi\n" : roff(line) + "\n");
  auto positionals = app.get_options([](const CLI::Option* o) { return o->get_positional() && !o->nonpositional(); });
  if (!positionals.empty()) {
    s << ".SH ARGUMENTS\n";
    for (const CLI::Option* o : positionals)
      s << ".TP\n.B " << roff(option_label(*o)) << "\n" << roff(o->get_description()) << "\n";
  }
  s << ".SH OPTIONS\n";
  for (const CLI::Option* o : app.get_options([](const CLI::Option* o) { return o->nonpositional(); }))
    s << ".TP\n.B " << roff(option_label(*o)) << "\n" << roff(o->get_description()) << "\n";
  s << ".SH EXIT STATUS\n0 ok; 1 when the answer is \"no\" (differences, conflicts, problems found, "
       "nothing to commit); 2 on an error, with a message on standard error and the repository "
       "left as it was.\n";
  s << ".SH SEE ALSO\n.BR mvcs (1)\n";
  return s.str();
}

std::string man_index_page() {
  std::ostringstream s;
  s << header("MVCS");
  s << ".SH NAME\nmvcs \\- version control for polygonal meshes\n";
  s << ".SH SYNOPSIS\n.B mvcs\n.I command\n[\\fIargs\\fR]\n";
  s << ".SH DESCRIPTION\nmvcs works like git, and understands meshes: it stores each version of a mesh "
       "as a delta of faces, and diffs and merges meshes element by element. Each command has its "
       "own page, \\fBmvcs\\-\\fIcommand\\fR(1), and prints its options with \\fB\\-\\-help\\fR.\n";
  s << ".SH COMMANDS\n";
  for (const CommandInfo& c : command_table())
    s << ".TP\n.BR mvcs\\-" << roff(c.name) << " (1)\n" << roff(c.summary) << "\n";
  return s.str();
}

size_t write_man_pages(const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  vcs::write_file_atomic(dir / "mvcs.1", man_index_page());
  size_t n = 1;
  for (const CommandInfo& c : command_table())
    describe_command(c, [&](CLI::App& app) {
      vcs::write_file_atomic(dir / (std::string("mvcs-") + c.name + ".1"), man_page(c, app));
      ++n;
    });
  return n;
}

}  // namespace mvcs::commands
