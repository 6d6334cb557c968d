#include "cli/command_line.hpp"

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string_view>
#include <utility>

#include "cli/suggest.hpp"
#include "cli/version.hpp"

namespace swarm::cli {
namespace {

std::string Joined(const std::vector<std::string>& words, const char* separator) {
  std::string out;
  for (const std::string& w : words) {
    if (!out.empty()) out += separator;
    out += w;
  }
  return out;
}

// "-1", "2.5e-3": a value, not an option.
bool IsNumber(const std::string& word) {
  char* end = nullptr;
  std::strtod(word.c_str(), &end);
  return end != word.c_str() && *end == '\0';
}

std::vector<const CLI::App*> Subcommands(const CLI::App& app) {
  return app.get_subcommands([](const CLI::App*) { return true; });
}

const CLI::Option* FindOption(const CLI::App& scope, const std::string& name) {
  for (const CLI::App* a = &scope; a != nullptr;
       a = a->get_fallthrough() ? a->get_parent() : nullptr) {
    for (const CLI::Option* o : a->get_options()) {
      if (o->nonpositional() && o->check_name(name)) return o;
    }
  }
  return nullptr;
}

std::vector<std::string> OptionNames(const CLI::App& scope) {
  std::vector<std::string> names;
  for (const CLI::Option* o : scope.get_options()) {
    for (const std::string& l : o->get_lnames()) names.push_back("--" + l);
    for (const std::string& s : o->get_snames()) names.push_back("-" + s);
  }
  return names;
}

std::string CommandPath(const CLI::App& scope, const std::string& program) {
  return scope.get_parent() == nullptr ? program : program + " " + scope.get_name();
}

std::string UnknownCommand(const CLI::App& app, const std::string& program,
                           const std::string& word) {
  std::vector<std::string> names;
  for (const CLI::App* s : Subcommands(app)) names.push_back(s->get_name());
  std::string message = program + ": unknown command '" + word + "'";
  if (const std::optional<std::string> near = Closest(word, names)) {
    message += "; did you mean '" + *near + "'?";
  }
  return message + "\ncommands:\n" + SubcommandList(app) + "Run '" + program +
         " COMMAND --help' for the options of one.\n";
}

}  // namespace

std::string VersionText() {
  std::string text = kProjectVersion;
  if (std::string_view(kGitDescribe).empty()) return text;
  return text + " (git " + kGitDescribe + ")";
}

std::string ExitStatusFooter(const std::vector<std::string>& extra) {
  std::string footer =
      "Exit status:\n"
      "  0    ok\n"
      "  1    run failure (an error while running)\n"
      "  2    bad input (usage, option value, config, checkpoint or folder)\n";
  for (const std::string& line : extra) footer += "  " + line + "\n";  // codes between 2 and 130
  return footer + "  130  interrupted (SIGINT or SIGTERM)\n";
}

CLI::Option* Choice(CLI::Option* option, const std::vector<std::string>& choices,
                    const std::optional<std::string>& default_value) {
  const std::string readable = Joined(choices, " | ");
  option->check(CLI::Validator(
      [choices, readable](const std::string& value) {
        for (const std::string& c : choices) {
          if (value == c) return std::string();
        }
        return "must be one of " + readable + ", not '" + value + "'";
      },
      ""));
  option->option_text(readable);
  if (default_value) {
    option->description(option->get_description() + " (default: " + *default_value + ")");
  }
  return option;
}

void Decorate(CLI::App* app, const std::string& program, const std::string& footer) {
  app->set_version_flag("--version", program + " " + VersionText(), "print the version and exit");
  std::vector<CLI::App*> scopes = {app};
  for (CLI::App* s : app->get_subcommands([](CLI::App*) { return true; })) scopes.push_back(s);
  for (CLI::App* s : scopes) {
    s->footer(footer);
    if (s != app) s->fallthrough();
  }
  // CLI11 reports every usage error through the app, also those of a subcommand.
  app->failure_message([program](const CLI::App*, const CLI::Error& e) {
    return program + ": " + std::string(e.what()) + " (see " + program + " --help)\n";
  });
}

std::string SubcommandList(const CLI::App& app) {
  std::size_t width = 0;
  for (const CLI::App* s : Subcommands(app)) width = std::max(width, s->get_name().size());
  std::ostringstream out;
  for (const CLI::App* s : Subcommands(app)) {
    out << "  " << s->get_name() << std::string(width + 2 - s->get_name().size(), ' ')
        << s->get_description() << "\n";
  }
  return out.str();
}

std::optional<std::string> CheckWords(const CLI::App& app, const std::string& program, int argc,
                                      const char* const* argv) {
  const bool has_commands = !Subcommands(app).empty();
  const CLI::App* scope = &app;
  bool value_next = false;  // the previous word was an option that takes a value
  bool help_or_version = false;
  for (int i = 1; i < argc; ++i) {
    const std::string word = argv[i];
    if (word == "--") break;
    if (value_next) {
      value_next = false;
      continue;
    }
    if (word.size() > 1 && word.front() == '-' && !IsNumber(word)) {
      const std::string name = word.substr(0, word.find('='));
      const CLI::Option* option = FindOption(*scope, name);
      if (option == nullptr) {
        const std::string path = CommandPath(*scope, program);
        std::string message = path + ": unknown option '" + name + "'";
        if (const std::optional<std::string> near = Closest(name, OptionNames(*scope))) {
          message += "; did you mean '" + *near + "'?";
        }
        return message + " (see " + path + " --help)\n";
      }
      help_or_version = help_or_version || name == "-h" || name == "--help" || name == "--version";
      value_next = option->get_type_size_max() > 0 && name.size() == word.size();
      continue;
    }
    if (scope == &app && has_commands) {
      const CLI::App* command = nullptr;
      for (const CLI::App* s : Subcommands(app)) {
        if (s->check_name(word)) command = s;
      }
      if (command == nullptr) return UnknownCommand(app, program, word);
      scope = command;
    }
  }
  if (has_commands && scope == &app && !help_or_version) {
    return program + ": a command is required\ncommands:\n" + SubcommandList(app) + "Run '" +
           program + " COMMAND --help' for the options of one.\n";
  }
  return std::nullopt;
}

std::optional<int> Parse(CLI::App* app, const std::string& program, int argc,
                         const char* const* argv) {
  if (const std::optional<std::string> refused = CheckWords(*app, program, argc, argv)) {
    std::cerr << *refused;
    return kExitBadInput;
  }
  try {
    app->parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app->exit(e) == 0 ? kExitOk : kExitBadInput;
  }
  return std::nullopt;
}

}  // namespace swarm::cli
