// gyrophase: the command-line entry point. Thin glue: every subcommand lives in its own
// <name>_command.cpp (see command.h for the contract and the exit statuses).

#include <csignal>
#include <iostream>

#include "cli/cli_reference.h"
#include "cli/command.h"
#include "cli/parse_errors.h"
#include "cli/provenance.h"
#include "cli/verbosity.h"
#include "model/error.h"

int main(int argc, char** argv) {
  CLI::App app{
      "gyrophase: angular motion of an unbalanced rotor in a non-contact gyroscope suspension\n"
      "(Linkov & Urman 1985). Without SCENE every command uses the built-in default scene.",
      "gyrophase"};  // the name in usage lines, whatever path the binary was run by
  app.set_version_flag("--version", std::string("gyrophase ") + GYROPHASE_VERSION);
  app.footer(
      "The model, its equations (with the paper's numbers) and the paper's misprints that\n"
      "gyrophase corrects: docs/model.md in the source tree. Every option: README.md.");
  // Over a file-size limit (ulimit -f), a write fails with EFBIG and the command reports it
  // (exit 2, no partial file) instead of being killed by SIGXFSZ mid-write.
  std::signal(SIGXFSZ, SIG_IGN);
  app.fallthrough(false);
  gyrophase::cli::RegisterSpinupCommand(app);
  gyrophase::cli::RegisterPortraitCommand(app);
  gyrophase::cli::RegisterOrbitCommand(app);
  gyrophase::cli::RegisterDriftCommand(app);
  gyrophase::cli::RegisterAnimateCommand(app);
  gyrophase::cli::RegisterSimulateCommand(app);
  gyrophase::cli::RegisterValidateCommand(app);
  gyrophase::cli::RegisterSweepCommand(app);
  gyrophase::cli::RegisterSweepMergeCommand(app);
  gyrophase::cli::RegisterHashCommand(app);
  gyrophase::cli::RegisterCheckCommand(app);
  gyrophase::cli::RegisterHelpCommand(app);
  for (CLI::App* command : app.get_subcommands([](const CLI::App*) { return true; }))
    gyrophase::cli::AddVerbosityFlags(*command);
  // Hidden (no group): the build writes the man page and the bash completion with them.
  bool man_page = false, bash_completion = false;
  app.add_flag("--man-page", man_page, "Print gyrophase(1) in roff")->group("");
  app.add_flag("--bash-completion", bash_completion, "Print the bash completion")->group("");
  app.require_subcommand(0, 1);
  app.final_callback([&] {
    if (man_page) std::cout << gyrophase::cli::ManPage(app, GYROPHASE_VERSION);
    if (bash_completion) std::cout << gyrophase::cli::BashCompletion(app);
    if (!man_page && !bash_completion && app.get_subcommands().empty())
      throw CLI::RequiredError("A subcommand");
  });
  gyrophase::cli::SetCommandLine(argc, argv);
  try {
    app.parse(argc, argv);
    for (const CLI::App* command : app.get_subcommands())
      gyrophase::cli::ReportResources(command->get_name());
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const gyrophase::cli::ExitStatus& e) {
    return e.status();
  } catch (const CLI::ParseError& e) {
    std::cerr << gyrophase::cli::ParseErrorMessage(app, e);
    return 2;
  } catch (const gyrophase::InputError& e) {
    std::cerr << "gyrophase: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "gyrophase: internal error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
