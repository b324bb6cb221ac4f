#include "cli/parse_errors.h"

#include <string_view>
#include <vector>

#include "io/toml_reader.h"

namespace gyrophase::cli {
namespace {

// The command being parsed (the deepest selected subcommand), or the app itself.
const CLI::App* Selected(const CLI::App& app) {
  const CLI::App* at = &app;
  for (;;) {
    const std::vector<CLI::App*> selected = at->get_subcommands();
    if (selected.empty()) return at;
    at = selected.front();
  }
}

std::string Suggestion(const std::string& word, const CLI::App& command, bool top) {
  std::vector<std::string> names;
  if (word.rfind("-", 0) == 0) {
    for (const CLI::Option* o : command.get_options()) {
      if (o->get_group().empty()) continue;
      for (const std::string& l : o->get_lnames()) names.push_back("--" + l);
      for (const std::string& s : o->get_snames()) names.push_back("-" + s);
    }
  } else if (top) {
    for (const CLI::App* c : command.get_subcommands([](const CLI::App*) { return true; }))
      names.push_back(c->get_name());
  }
  const std::vector<std::string_view> allowed(names.begin(), names.end());
  const auto nearest = io::NearestKey(word, allowed);
  return nearest ? " (did you mean '" + std::string(*nearest) + "'?)" : "";
}

}  // namespace

std::string ParseErrorMessage(const CLI::App& app, const CLI::ParseError& error) {
  const CLI::App* command = Selected(app);
  const bool top = command == &app;
  std::string message = error.what();
  if (dynamic_cast<const CLI::ExtrasError*>(&error) != nullptr) {
    // "The following argument(s) was/were not expected: A B": a suggestion for the first.
    const std::size_t colon = message.rfind(": ");
    if (colon != std::string::npos) {
      std::string first = message.substr(colon + 2);
      first = first.substr(0, first.find(' '));
      message += Suggestion(first, *command, top);
    }
  }
  const std::string help =
      top ? "gyrophase --help" : "gyrophase " + command->get_name() + " --help";
  return "gyrophase: error: " + message + "\nRun '" + help + "' for the options.\n";
}

}  // namespace gyrophase::cli
