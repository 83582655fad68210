#include "arguments.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <utility>

#include "command_table.h"
#include "ts/client/client.h"
#include "ts/cmdline/values.h"

namespace ts::cli {
namespace {

using cmdline::AddOption;

const CommandSpec* FindCommand(std::string_view name) {
  const auto& commands = Commands();
  auto it = std::find_if(commands.begin(), commands.end(), [&](const CommandSpec& c) { return c.name == name; });
  return it == commands.end() ? nullptr : &*it;
}

// --token and --db are taken before the command and after it, among the command's own options.
void DeclareToken(CLI::App& app, Arguments& args) {
  AddOption(app, "--token", "TOKEN", args.token, cmdline::Verbatim(),
            "the access token for --server (default: the TUNNELSIGHT_TOKEN variable)");
}

// --db too: `tunnelsight backup --db FILE OUT` reads as well as `tunnelsight --db FILE backup OUT`.
void DeclareDb(CLI::App& app, Arguments& args) {
  AddOption(app, "--db", "FILE", args.db, cmdline::Verbatim(), "local mode: this database file (created when missing)");
}

void DeclareSource(CLI::App& app, Arguments& args) {
  DeclareDb(app, args);
  AddOption(
      app, "--server", "HOST:PORT",
      [&args](std::string_view text) {
        auto address = client::ParseHostPort(text);
        if (!address.ok()) return address.status();
        args.server = ServerAddress{address->first, address->second, std::string(text)};
        return Status::Ok();
      },
      "remote mode: ask this tunnelsight-server");
  DeclareToken(app, args);
  app.add_flag("--tls", args.tls.enabled, "the server speaks TLS (started with --tls-cert)");
  AddOption(
      app, "--tls-ca", "FILE",
      [&args](std::string_view text) {
        args.tls.enabled = true;
        args.tls.ca_file = std::string(text);
        return Status::Ok();
      },
      "implies --tls: the PEM certificate that vouches for the server (its CA, or its\n"
      "self-signed certificate), else the system's CAs");
}

void DeclareCommand(CLI::App& app, const CommandSpec& c, Arguments& args) {
  CLI::App* sub = app.add_subcommand(c.name, c.synopsis + "\n" + c.description);
  sub->group(c.server_only ? "Live experiments (--server HOST:PORT only)"
             : c.remote    ? "Commands (--db FILE or --server HOST:PORT)"
                           : "Commands (--db FILE only)");
  sub->preparse_callback([&args, name = c.name](std::size_t) { args.command = name; });
  for (std::size_t i = 0; i < c.operands.size(); ++i) {
    CLI::Option* operand = AddOption(
        *sub, c.operands[i].name, "",
        [&args](std::string_view text) {
          args.positional.emplace_back(text);
          return Status::Ok();
        },
        c.operands[i].description);
    operand->required(i < c.required_operands);
  }
  for (const OptionSpec& o : c.options) {
    const std::string& name = o.name;
    if (o.metavar.empty()) {
      sub->add_flag_callback("--" + name, [&args, name] { args.flags.insert(name); }, o.description);
    } else {
      AddOption(
          *sub, "--" + name, o.metavar,
          [&args, name](std::string_view text) {
            args.options[name] = std::string(text);
            return Status::Ok();
          },
          o.description);
    }
  }
  DeclareToken(*sub, args);
  DeclareDb(*sub, args);
}

void Declare(CLI::App& app, Arguments& args) {
  app.name("tunnelsight");
  app.description("Experiments in a database file (--db) or on a server (--server): import, describe, ask (docs/cli.md).");
  // A second command name on the line is an operand (an experiment may be called "list").
  app.require_subcommand(0, 1);
  DeclareSource(app, args);
  for (const CommandSpec& c : Commands()) DeclareCommand(app, c, args);
  app.footer(
      "With --server, import, delete and the live experiments' commands need a token of role write (--token\n"
      "TOKEN or the TUNNELSIGHT_TOKEN variable), import --replace role admin; import --fds and export need --db.\n"
      "tunnelsight COMMAND --help lists that command's options.");
}

std::string WrongNumber(const std::string& command) {
  const CommandSpec* spec = FindCommand(command);
  return "wrong number of arguments: " + (spec ? spec->Usage() : command);
}

// The tool's words for what CLI11 refuses: options before the command belong to the tool, those
// after it to the command; a missing or surplus operand is the wrong number of arguments.
cmdline::Wording Words() {
  cmdline::Wording words;
  words.unknown = [](const CLI::App& where, const std::string& arg) {
    const bool option = arg.starts_with("-");
    if (where.get_parent() == nullptr) return (option ? "unknown option '" : "unknown command '") + arg + "'";
    if (option) return "'" + where.get_name() + "' has no option '" + arg + "'";
    return WrongNumber(where.get_name());
  };
  words.missing = [](const CLI::App& where, const CLI::Option&) { return WrongNumber(where.get_name()); };
  return words;
}

// What one option allows only beside another, in the order the messages were always checked.
Status CheckModes(const Arguments& args) {
  if (args.db && args.server) return Status::InvalidArgument("--db and --server exclude each other");
  if (args.tls.enabled && !args.server) return Status::InvalidArgument("--tls and --tls-ca need --server");
  if (!args.db && !args.server) return Status::InvalidArgument("--db FILE or --server HOST:PORT is required");
  if (args.server && !FindCommand(args.command)->remote)
    return Status::InvalidArgument("'" + args.command + "' works on a database file only (--db FILE)");
  if (args.db && FindCommand(args.command)->server_only)
    return Status::InvalidArgument("'" + args.command + "' works with a server only (--server HOST:PORT)");
  if (args.token && !args.server) return Status::InvalidArgument("--token works with --server only");
  if (args.server && args.command == "import" &&
      (args.flags.count("fds") || args.options.count("tunnel") || args.options.count("name") ||
       args.options.count("scale") || args.options.count("scale-factor")))
    return Status::InvalidArgument("import --fds works on a database file only (--db FILE)");
  if (args.db && args.flags.count("replace"))
    return Status::InvalidArgument("--replace works with --server only (locally: delete NAME, then import)");
  return Status::Ok();
}

}  // namespace

std::string UsageText(std::string_view command) {
  Arguments unused;
  return cmdline::Help([&unused](CLI::App& app) { Declare(app, unused); },
                       FindCommand(command) ? command : std::string_view());
}

Result<Arguments> ParseArguments(const std::vector<std::string>& argv, cmdline::Refusal* refusal) {
  Arguments args;
  const std::vector<std::string_view> views(argv.begin(), argv.end());
  auto parsed = cmdline::Parse([&args](CLI::App& app) { Declare(app, args); }, views, refusal, Words());
  if (!parsed.ok()) return parsed.status();
  if (*parsed == cmdline::Parsed::kHelp) {
    args.help = true;
    return args;
  }
  Status modes = args.command.empty() ? Status::InvalidArgument("no command given") : CheckModes(args);
  if (!modes.ok()) {
    if (refusal) *refusal = cmdline::Refusal::kUsage;
    return modes;
  }
  return args;
}

Result<double> NumberArgument(const std::string& flag, std::string_view text) {
  while (!text.empty() && text.front() == ' ') text.remove_prefix(1);
  while (!text.empty() && text.back() == ' ') text.remove_suffix(1);
  if (auto v = cmdline::ParseNumber(text)) return *v;
  return Status::InvalidArgument("--" + flag + ": '" + std::string(text) + "' is not a number");
}

}  // namespace ts::cli
