#include "ts/cmdline/parse.h"

#include <CLI/CLI.hpp>

#include <exception>
#include <memory>
#include <optional>
#include <vector>

namespace ts::cmdline {
namespace {

// Set before the declaration runs: options and sub-commands inherit these.
void Configure(CLI::App& app) {
  app.set_help_flag("-h,--help", "this text");
  // Parse names what nothing took itself, in the program's words, instead of CLI11's ExtrasError.
  app.allow_extras();
  // As the hand-written parsers did: a repeated option replaces what it said before.
  app.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  auto formatter = std::make_shared<CLI::Formatter>();
  formatter->label("Usage", "usage");
  formatter->label("SUBCOMMAND", "COMMAND");
  formatter->column_width(34);
  app.formatter(formatter);
}

std::string DefaultUnknown(const CLI::App&, const std::string& arg) { return "unknown flag '" + arg + "'"; }

std::string DefaultMissing(const CLI::App&, const CLI::Option& option) {
  const std::string& metavar = option.get_type_name();
  return option.get_name() + (metavar.empty() ? "" : " " + metavar) + " is required";
}

// `app` and every sub-command declared under it, parsed or not.
template <typename F>
void EachApp(const CLI::App& app, F&& visit) {
  visit(app);
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) EachApp(*sub, visit);
}

// CLI11 would take "--flag=yes" as true; the programs never did: a flag takes no value.
Status FlagsTakeNoValue(const CLI::App& app, std::span<const std::string_view> args) {
  for (std::string_view arg : args) {
    const std::size_t eq = arg.find('=');
    if (!arg.starts_with("--") || eq == std::string_view::npos) continue;
    const std::string name(arg.substr(2, eq - 2));
    bool flag = false;
    EachApp(app, [&](const CLI::App& a) {
      for (const CLI::Option* o : a.get_options()) flag = flag || (o->check_lname(name) && o->get_expected_max() == 0);
    });
    if (flag) return Status::InvalidArgument("--" + name + " takes no value");
  }
  return Status::Ok();
}

// The first argument nothing took, in command-line order: the program's own before its
// sub-command's (everything after a sub-command's name goes to it).
std::optional<std::string> Unknown(const CLI::App& app, const Wording& wording) {
  if (const auto rest = app.remaining(false); !rest.empty()) return wording.unknown(app, rest.front());
  for (const CLI::App* sub : app.get_subcommands()) {
    if (auto found = Unknown(*sub, wording)) return found;
  }
  return std::nullopt;
}

// The first required option or operand left out, the program's before its sub-command's.
std::optional<std::string> Missing(const CLI::App& app, const Wording& wording) {
  for (const CLI::Option* o : app.get_options()) {
    if (o->get_required() && o->count() == 0) return wording.missing(app, *o);
  }
  for (const CLI::App* sub : app.get_subcommands()) {
    if (auto found = Missing(*sub, wording)) return found;
  }
  return std::nullopt;
}

// An option with no value can only be the last argument: values are taken whatever they look like.
std::string NeedsAValue(std::span<const std::string_view> args) {
  const std::string_view last = args.empty() ? std::string_view("option") : args.back();
  return std::string(last.substr(0, last.find('='))) + " needs a value";
}

}  // namespace

Result<Parsed> Parse(const Declaration& declare, std::span<const std::string_view> args, Refusal* refusal,
                     const Wording& wording) {
  Wording words = wording;
  if (!words.unknown) words.unknown = DefaultUnknown;
  if (!words.missing) words.missing = DefaultMissing;
  Refusal kind = Refusal::kUsage;
  auto refuse = [&](Refusal k, std::string message) {
    kind = k;
    return Status::InvalidArgument(std::move(message));
  };
  Result<Parsed> result = Parsed::kOptions;
  try {
    CLI::App app;
    Configure(app);
    declare(app);
    if (Status s = FlagsTakeNoValue(app, args); !s.ok()) {
      result = refuse(Refusal::kUsage, s.message());
    } else {
      // CLI11 takes the arguments last first.
      std::vector<std::string> reversed(args.rbegin(), args.rend());
      try {
        app.parse(reversed);
        if (auto unknown = Unknown(app, words)) result = refuse(Refusal::kUsage, *unknown);
      } catch (const CLI::CallForHelp&) {
        result = Parsed::kHelp;
      } catch (const CLI::ParseError& e) {
        // What nothing took came before the argument that stopped the parse.
        if (auto unknown = Unknown(app, words)) {
          result = refuse(Refusal::kUsage, *unknown);
        } else if (dynamic_cast<const CLI::ValidationError*>(&e) || dynamic_cast<const CLI::ConversionError*>(&e)) {
          result = refuse(Refusal::kValue, e.what());
        } else if (dynamic_cast<const CLI::RequiredError*>(&e)) {
          result = refuse(Refusal::kUsage, Missing(app, words).value_or(e.what()));
        } else if (dynamic_cast<const CLI::ArgumentMismatch*>(&e)) {
          result = refuse(Refusal::kUsage, NeedsAValue(args));
        } else {
          result = refuse(Refusal::kUsage, e.what());
        }
      }
    }
  } catch (const std::exception& e) {
    // CLI11 refused the declaration itself (a name twice, a bad name): a bug, not the user's.
    result = Status::Internal(std::string("command-line declaration: ") + e.what());
  }
  if (refusal && !result.ok()) *refusal = kind;
  return result;
}

std::string Help(const Declaration& declare, std::string_view command) {
  try {
    CLI::App app;
    Configure(app);
    declare(app);
    if (command.empty()) return app.help();
    return app.get_subcommand(std::string(command))->help(app.get_name());
  } catch (const std::exception& e) {
    return std::string("command-line declaration: ") + e.what() + "\n";
  }
}

}  // namespace ts::cmdline
