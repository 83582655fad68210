#include "arguments.h"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "ts/client/client.h"

namespace ts::cli {

const std::vector<CommandSpec>& Commands() {
  // One row per command reads better than one line per member.
  // clang-format off
  static const std::vector<CommandSpec> kCommands = {
      {"import", {"fds", "replace", "json"}, {"tunnel", "name", "scale", "scale-factor"}, 1, 2,
       "import BUNDLE_DIR [--replace] [--json] | import --fds CASE.fds CASE_devc.csv [--tunnel L,W,H] [--name NAME] "
       "[--scale full|model --scale-factor N]",
       true},
      {"list", {"json"}, {}, 0, 0, "list [--json]", true},
      {"info", {"json"}, {}, 1, 1, "info NAME [--json]", true},
      {"delete", {"json"}, {}, 1, 1, "delete NAME [--json]", true},
      {"export", {}, {}, 2, 2, "export NAME DIR"},
      {"probe", {"json"}, {"t", "at", "fields", "method"}, 1, 1,
       "probe NAME --t T --at x,y,z[;x,y,z...] [--fields f1,f2...] [--method trend|pile|idw|rbf|delaunay] [--json]", true},
      {"visibility", {"json"}, {"t", "from", "dir", "method", "step"}, 1, 1,
       "visibility NAME --t T --from x,y,z --dir dx,dy,dz [--method M] [--step S] [--json]", true},
      {"dose", {"json", "no-band"}, {"route", "speed", "start", "at", "from", "to", "mode", "activity", "rule", "method", "band"}, 1, 1,
       "dose NAME (--route FILE [--speed V --start T] | --at x,y,z --from T0 --to T1) [--mode seed|fds] "
       "[--activity rest|light|heavy] [--rule trapezoid|seed-samples] [--method M] [--band S | --no-band] [--json]", true},
      {"sweep", {"json", "no-band"}, {"route", "speed", "from", "to", "every", "mode", "activity", "rule", "method", "band"}, 1, 1,
       "sweep NAME --route FILE --speed V --from T0 --to T1 --every DT [--mode seed|fds] [--method M] [--band S | --no-band] [--json]", true},
      {"series", {"json"}, {}, 2, 2, "series NAME SENSOR_ID [--json]", true},
  };
  // clang-format on
  return kCommands;
}

std::string UsageText() {
  std::string text =
      "usage: tunnelsight (--db FILE | --server HOST:PORT [--token TOKEN] [--tls [--tls-ca FILE]]) COMMAND [ARGS]\n"
      "  --tls: the server speaks TLS (started with --tls-cert); --tls-ca FILE: the PEM certificate that\n"
      "  vouches for it (its CA, or its self-signed certificate), else the system's CAs\n"
      "commands (those marked * also with --server, where import and delete need a token of role write\n"
      "from --token or TUNNELSIGHT_TOKEN; import --replace needs --server and role admin, --fds needs --db):\n";
  for (const auto& c : Commands()) text += std::string(c.remote ? "* " : "  ") + c.usage + "\n";
  return text;
}

Result<Arguments> ParseArguments(const std::vector<std::string>& argv) {
  Arguments args;
  std::size_t i = 0;
  // Global options come before the command.
  for (; i < argv.size() && argv[i].starts_with("--"); ++i) {
    if (argv[i] == "--help" || argv[i] == "-h") {
      args.help = true;
    } else if (argv[i] == "--db") {
      if (i + 1 >= argv.size()) return Status::InvalidArgument("--db needs a FILE");
      args.db = argv[++i];
    } else if (argv[i] == "--server") {
      if (i + 1 >= argv.size()) return Status::InvalidArgument("--server needs HOST:PORT");
      const std::string& text = argv[++i];
      auto address = client::ParseHostPort(text);
      if (!address.ok()) return Status::InvalidArgument("--server: " + address.status().message());
      args.server = ServerAddress{address->first, address->second, text};
    } else if (argv[i] == "--token") {
      if (i + 1 >= argv.size()) return Status::InvalidArgument("--token needs a TOKEN");
      args.token = argv[++i];
    } else if (argv[i] == "--tls") {
      args.tls.enabled = true;
    } else if (argv[i] == "--tls-ca") {
      if (i + 1 >= argv.size()) return Status::InvalidArgument("--tls-ca needs a FILE");
      args.tls.enabled = true;
      args.tls.ca_file = argv[++i];
    } else {
      return Status::InvalidArgument("unknown option '" + argv[i] + "'");
    }
  }
  if (args.help) return args;
  if (i >= argv.size()) return Status::InvalidArgument("no command given");
  args.command = argv[i++];
  const auto& commands = Commands();
  auto spec =
      std::find_if(commands.begin(), commands.end(), [&](const CommandSpec& c) { return c.name == args.command; });
  if (spec == commands.end()) return Status::InvalidArgument("unknown command '" + args.command + "'");
  for (; i < argv.size(); ++i) {
    const std::string& a = argv[i];
    if (a == "--help" || a == "-h") {
      args.help = true;
    } else if (a == "--token") {
      if (i + 1 >= argv.size()) return Status::InvalidArgument("--token needs a TOKEN");
      args.token = argv[++i];
    } else if (a.starts_with("--")) {
      const std::string name = a.substr(2);
      if (spec->flags.count(name)) {
        args.flags.insert(name);
      } else if (spec->valued.count(name)) {
        if (i + 1 >= argv.size()) return Status::InvalidArgument(a + " needs a value");
        args.options[name] = argv[++i];
      } else {
        return Status::InvalidArgument("'" + args.command + "' has no option '" + a + "'");
      }
    } else {
      args.positional.push_back(a);
    }
  }
  if (args.help) return args;
  if (args.positional.size() < spec->min_positional || args.positional.size() > spec->max_positional)
    return Status::InvalidArgument("wrong number of arguments: " + spec->usage);
  if (args.db && args.server) return Status::InvalidArgument("--db and --server exclude each other");
  if (args.tls.enabled && !args.server) return Status::InvalidArgument("--tls and --tls-ca need --server");
  if (!args.db && !args.server) return Status::InvalidArgument("--db FILE or --server HOST:PORT is required");
  if (args.server && !spec->remote)
    return Status::InvalidArgument("'" + args.command + "' works on a database file only (--db FILE)");
  if (args.token && !args.server) return Status::InvalidArgument("--token works with --server only");
  if (args.server && (args.flags.count("fds") || args.options.count("tunnel") || args.options.count("name") ||
                      args.options.count("scale") || args.options.count("scale-factor")))
    return Status::InvalidArgument("import --fds works on a database file only (--db FILE)");
  if (args.db && args.flags.count("replace"))
    return Status::InvalidArgument("--replace works with --server only (locally: delete NAME, then import)");
  return args;
}

Result<double> NumberArgument(const std::string& flag, std::string_view text) {
  double v = 0;
  while (!text.empty() && text.front() == ' ') text.remove_prefix(1);
  while (!text.empty() && text.back() == ' ') text.remove_suffix(1);
  auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  if (r.ec != std::errc() || r.ptr != text.data() + text.size() || !std::isfinite(v))
    return Status::InvalidArgument("--" + flag + ": '" + std::string(text) + "' is not a number");
  return v;
}

}  // namespace ts::cli
