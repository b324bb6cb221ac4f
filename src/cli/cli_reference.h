#pragma once
// The command line's reference, generated from its CLI11 definition (the same one --help
// prints), so that it cannot drift from the options:
//   ManPage         gyrophase(1) in roff (man(7) macros): NAME, SYNOPSIS, DESCRIPTION, one
//                   subsection per command with every option, EXIT STATUS, FILES, SEE ALSO
//   BashCompletion  a bash completion script: commands, then each command's options, with
//                   file names completed for options that take a FILE and after the command
// The build writes both (gyrophase --man-page, --bash-completion, hidden options) and
// `cmake --install` installs them (share/man/man1, share/bash-completion/completions).

#include <CLI/CLI.hpp>
#include <string>
#include <string_view>

namespace gyrophase::cli {

std::string ManPage(const CLI::App& app, std::string_view version);
std::string BashCompletion(const CLI::App& app);

// `gyrophase help [COMMAND]`: the help of COMMAND (as COMMAND --help), or of gyrophase.
void RegisterHelpCommand(CLI::App& app);

}  // namespace gyrophase::cli
