#pragma once
/// What every bnl-swarm executable's command line shares (CLI11): `--version` from the one
/// generated version (cli/version.hpp), the exit statuses in every `--help` footer, choice
/// options that read "a | b" in help and errors, and the refusal of unknown commands and
/// options with "did you mean".

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

namespace swarm::cli {

/// Exit statuses shared by every command (README "Exit status").
inline constexpr int kExitOk = 0;
inline constexpr int kExitRunFailure = 1;
inline constexpr int kExitBadInput = 2;
/// A run's process (swarm-world, swarm-learner, swarm-agent) could not write its results (disk
/// full, quota, read-only, I/O error: idl/files/file_write.hpp). `swarm run` restarts such a
/// process at most once and then ends the run with kExitRunFailure, naming the file and reason.
inline constexpr int kExitCannotWrite = 5;
/// kExitCannotWrite's line for ExitStatusFooter of those processes.
inline constexpr const char* kExitCannotWriteHelp =
    "5    cannot write its results (disk full, quota, read-only, I/O error)";
inline constexpr int kExitInterrupted = 130;

/// "0.1.0 (git v0.1-3-gabc1234)", or "0.1.0" when no git describe was captured.
std::string VersionText();

/// The `--help` footer: exit statuses 0, 1, 2, the `extra` ones (e.g. "3    DDS
/// discovery timed out"), one per line, then 130: in numeric order when extra lies in 3-129.
std::string ExitStatusFooter(const std::vector<std::string>& extra = {});

/// Restricts `option` to one of `choices`: its help reads "a | b" followed by the description
/// and "(default: D)" when `default_value` is given; a refusal reads
/// "--name: must be one of a | b, not 'x'". Returns `option`.
CLI::Option* Choice(CLI::Option* option, const std::vector<std::string>& choices,
                    const std::optional<std::string>& default_value = std::nullopt);

/// Gives `app` --version (prints "program VERSION" and exits 0), the `footer` under the --help of
/// it and of every subcommand (add those first), and one-line usage errors
/// "program: MESSAGE (see program --help)". Subcommands fall through to the app, so
/// `program COMMAND --version` works too.
void Decorate(CLI::App* app, const std::string& program, const std::string& footer);

/// The subcommands of `app` with their one-line descriptions, one per line, indented.
std::string SubcommandList(const CLI::App& app);

/// Checks argv before CLI11 parses it, for what CLI11 reports badly: no command given to an app
/// that has subcommands, an unknown command, or an option the command does not have. Returns
/// what to print on stderr (ending in a newline) before exiting with kExitBadInput: the unknown
/// word named, "did you mean" when a known one is close (cli/suggest.hpp), and for commands the
/// list of them. nullopt when every word is known.
std::optional<std::string> CheckWords(const CLI::App& app, const std::string& program, int argc,
                                      const char* const* argv);

/// CheckWords, then CLI11's parse. Returns nullopt when the command is to run, else the exit
/// status: kExitOk after --help or --version, kExitBadInput after a usage error (its message
/// printed on stderr).
std::optional<int> Parse(CLI::App* app, const std::string& program, int argc,
                         const char* const* argv);

}  // namespace swarm::cli
