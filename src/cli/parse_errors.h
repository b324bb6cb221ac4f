#pragma once
// CLI11's parse errors in gyrophase's own form: "gyrophase: error: MESSAGE" on stderr (exit
// status 2, as for every input error), with the nearest command or option suggested for one
// that is not known (io/toml_reader.h NearestKey, the rule the scene files' keys use):
//   gyrophase: error: The following argument was not expected: --dpii (did you mean '--dpi'?)
//   Run 'gyrophase portrait --help' for the options.

#include <CLI/CLI.hpp>
#include <string>

namespace gyrophase::cli {

std::string ParseErrorMessage(const CLI::App& app, const CLI::ParseError& error);

}  // namespace gyrophase::cli
