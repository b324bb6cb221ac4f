#include "cli/cli_reference.h"

#include <iostream>
#include <sstream>

#include "cli/command.h"
#include "model/error.h"

namespace gyrophase::cli {
namespace {

// Text for roff: backslashes doubled, a leading '.' or '\'' protected, '-' as \-.
std::string Roff(std::string_view text) {
  std::string out;
  bool line_start = true;
  for (char c : text) {
    if (line_start && (c == '.' || c == '\'')) out += "\\&";
    if (c == '\\')
      out += "\\\\";
    else if (c == '-')
      out += "\\-";
    else
      out += c;
    line_start = c == '\n';
  }
  return out;
}

std::vector<const CLI::App*> Commands(const CLI::App& app) {
  std::vector<const CLI::App*> commands;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
    commands.push_back(sub);
  return commands;
}

// The option's names as written ("-o, --output") and its value ("FILE"), visible options only.
struct OptionText {
  std::string names, value, description;
  bool positional = false;
};
std::vector<OptionText> Options(const CLI::App& command) {
  std::vector<OptionText> out;
  for (const CLI::Option* o : command.get_options()) {
    if (o->get_group().empty()) continue;  // hidden
    OptionText t;
    t.positional = o->get_positional();
    if (t.positional) {
      t.names = o->get_name();
    } else {
      for (const std::string& s : o->get_snames()) t.names += (t.names.empty() ? "-" : ", -") + s;
      for (const std::string& l : o->get_lnames()) t.names += (t.names.empty() ? "--" : ", --") + l;
    }
    if (o->get_type_size() != 0) t.value = o->get_type_name();
    t.description = o->get_description();
    out.push_back(std::move(t));
  }
  return out;
}

}  // namespace

std::string ManPage(const CLI::App& app, std::string_view version) {
  std::ostringstream m;
  m << ".TH GYROPHASE 1 \"\" \"gyrophase " << version << "\" \"User Commands\"\n"
    << ".SH NAME\ngyrophase \\- angular motion of an unbalanced rotor in a non-contact gyroscope "
       "suspension\n"
    << ".SH SYNOPSIS\n.B gyrophase\n.I COMMAND\n[\\fIOPTIONS\\fR]\n.br\n.B gyrophase help\n"
       "[\\fICOMMAND\\fR]\n"
    << ".SH DESCRIPTION\n"
    << Roff(app.get_description()) << "\n"
    << ".SH COMMANDS\n";
  for (const CLI::App* c : Commands(app)) {
    m << ".SS " << Roff(c->get_name()) << "\n" << Roff(c->get_description()) << "\n";
    for (const OptionText& o : Options(*c)) {
      m << ".TP\n\\fB" << Roff(o.names) << "\\fR";
      if (!o.value.empty()) m << " \\fI" << Roff(o.value) << "\\fR";
      m << "\n" << Roff(o.description) << "\n";
    }
  }
  m << ".SH EXIT STATUS\n"
    << ".TP\n0\nsuccess\n"
    << ".TP\n1\nan internal error (a bug of gyrophase); for check and hash \\-\\-compare, a "
       "mismatch\n"
    << ".TP\n2\nbad input: the message names the file, line, key, value and what is allowed; no "
       "partial output is left\n"
    << ".TP\n3\n\\-\\-strict and a validity warning\n"
    << ".SH FILES\n.TP\nshare/gyrophase/scenes/\nthe default scene and the paper's cases (TOML)\n"
    << ".SH SEE ALSO\nREADME.md and docs/model.md in the source tree: every option, the model, "
       "its equations and the printed paper's errata.\n";
  return m.str();
}

std::string BashCompletion(const CLI::App& app) {
  std::ostringstream b;
  std::string commands;
  for (const CLI::App* c : Commands(app)) commands += (commands.empty() ? "" : " ") + c->get_name();
  b << "# bash completion of gyrophase (generated from its command-line definition)\n"
    << "_gyrophase() {\n"
    << "  local cur=${COMP_WORDS[COMP_CWORD]} command=${COMP_WORDS[1]}\n"
    << "  if [ \"$COMP_CWORD\" -eq 1 ]; then\n"
    << "    COMPREPLY=($(compgen -W '" << commands << " --help --version' -- \"$cur\"))\n"
    << "    return\n"
    << "  fi\n"
    << "  local options=''\n"
    << "  case $command in\n";
  for (const CLI::App* c : Commands(app)) {
    std::string words;
    for (const OptionText& o : Options(*c)) {
      if (o.positional || o.names == "-h, --help") continue;
      std::string names = o.names;
      for (std::size_t at = 0; (at = names.find(", ", at)) != std::string::npos;)
        names.replace(at, 2, " ");
      words += (words.empty() ? "" : " ") + names;
    }
    b << "    " << c->get_name() << ") options='" << words << " --help' ;;\n";
  }
  b << "  esac\n"
    << "  if [[ $cur == -* ]]; then\n"
    << "    COMPREPLY=($(compgen -W \"$options\" -- \"$cur\"))\n"
    << "  else\n"
    << "    COMPREPLY=($(compgen -f -- \"$cur\"))\n"
    << "  fi\n"
    << "}\n"
    << "complete -o filenames -F _gyrophase gyrophase\n";
  return b.str();
}

void RegisterHelpCommand(CLI::App& app) {
  auto command = std::make_shared<std::string>();
  CLI::App* help = app.add_subcommand("help", "Print the help of COMMAND (as COMMAND --help)");
  help->add_option("command", *command, "A command (none: gyrophase's own help)");
  help->callback([&app, command] {
    if (command->empty()) {
      std::cout << app.help();
      return;
    }
    for (const CLI::App* c : Commands(app))
      if (c->get_name() == *command && *command != "help") {
        std::cout << c->help(app.get_name());
        return;
      }
    std::string names;
    for (const CLI::App* c : Commands(app))
      if (c->get_name() != "help") names += (names.empty() ? "" : ", ") + c->get_name();
    throw InputError("help " + *command + ": no such command; allowed: " + names);
  });
}

}  // namespace gyrophase::cli
