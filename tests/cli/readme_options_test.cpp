// The README documents exactly the command line that `--help` shows: every option that a
// command's --help lists appears in the README's "Command line" section, and every option that
// section names is one some command's --help lists. (An option added without documentation, or
// documentation of an option that was renamed, fails here.)

#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "cli_test.h"

namespace gyrophase::testing {
namespace {

std::set<std::string> LongOptions(const std::string& text) {
  std::set<std::string> options;
  const std::regex option(R"((^|[^A-Za-z0-9-])(--[a-z][a-z0-9]*(-[a-z0-9]+)*))");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), option);
       it != std::sregex_iterator(); ++it)
    options.insert((*it)[2]);
  return options;
}

// The commands `gyrophase --help` lists (its "SUBCOMMANDS:" block, one per line).
std::set<std::string> Commands() {
  const RunResult help = RunGyrophase("--help");
  EXPECT_EQ(help.status, 0) << help.output;
  std::set<std::string> commands;
  const auto block = help.output.find("Subcommands:");
  EXPECT_NE(block, std::string::npos) << help.output;
  std::istringstream lines(help.output.substr(block));
  std::string line;
  std::getline(lines, line);
  while (std::getline(lines, line)) {
    std::istringstream words(line);
    std::string word;
    if (words >> word) commands.insert(word);
  }
  return commands;
}

std::string ReadmeCommandLineSection() {
  std::ifstream in(GYROPHASE_SOURCE_DIR "/README.md");
  std::stringstream text;
  text << in.rdbuf();
  const std::string readme = text.str();
  const auto begin = readme.find("\n## Command line");
  const auto end = readme.find("\n## ", begin + 1);
  EXPECT_NE(begin, std::string::npos) << "README.md has no '## Command line' section";
  return readme.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
}

TEST(ReadmeOptions, EveryHelpOptionIsDocumentedAndEveryDocumentedOptionExists) {
  const std::set<std::string> commands = Commands();
  ASSERT_GE(commands.size(), 7u);  // spinup portrait orbit simulate animate hash check
  std::set<std::string> in_help = LongOptions(RunGyrophase("--help").output);
  for (const std::string& command : commands) {
    const RunResult help = RunGyrophase(command + " --help");
    ASSERT_EQ(help.status, 0) << command << ": " << help.output;
    for (const std::string& option : LongOptions(help.output)) in_help.insert(option);
  }
  const std::set<std::string> in_readme = LongOptions(ReadmeCommandLineSection());
  for (const std::string& option : in_help)
    EXPECT_TRUE(in_readme.contains(option)) << option << " is in --help but not in the README";
  for (const std::string& option : in_readme)
    EXPECT_TRUE(in_help.contains(option)) << option << " is in the README but in no --help";
}

}  // namespace
}  // namespace gyrophase::testing
