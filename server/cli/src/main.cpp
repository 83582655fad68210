// tunnelsight: the command-line tool. Exit status 0 on success, 1 on a user error (one line on
// stderr, also when the server cannot be reached), 2 on a usage error.
#include <unistd.h>

#include <cstdlib>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "analysis_commands.h"
#include "arguments.h"
#include "backup_commands.h"
#include "client_source.h"
#include "live_commands.h"
#include "local_commands.h"
#include "read_commands.h"
#include "remote_writes.h"
#include "status_command.h"
#include "ts/store/experiment_store.h"

namespace {

// A read or analysis command, its time options first moved from --since-ignition.
ts::Status RunQuestion(const ts::cli::Arguments& given, ts::cli::ClientSource& source) {
  if (ts::cli::IsStatusCommand(given.command)) return ts::cli::RunStatusCommand(given, source, std::cout);
  auto args = ts::cli::ResolveSinceIgnition(given, source);
  if (!args.ok()) return args.status();
  if (ts::cli::IsAnalysisCommand(args->command)) return ts::cli::RunAnalysisCommand(*args, source, std::cout);
  return ts::cli::RunReadCommand(*args, source, std::cout);
}

ts::Status RunLocal(const ts::cli::Arguments& args) {
  // On the file itself, not through a store: opening one would create or migrate the database.
  if (ts::cli::IsBackupCommand(args.command)) return ts::cli::RunBackupCommand(args, std::cout);
  auto store = ts::store::ExperimentStore::Open(*args.db);
  if (!store.ok()) return store.status();
  if (const auto& backup = (*store)->migration_backup()) {
    std::cerr << "tunnelsight: note: '" << *args.db << "' was backed up to '" << backup->file.string()
              << "' before its migration from schema " << backup->from_version << " to " << backup->to_version << "\n";
  }
  if (ts::cli::IsStoreCommand(args.command)) return ts::cli::RunStoreCommand(args, **store, std::cout);
  auto source = ts::cli::ClientSource::Local(**store, *args.db);
  return RunQuestion(args, *source);
}

int Run(const std::vector<std::string>& argv) {
  ts::cmdline::Refusal refusal{};
  auto args = ts::cli::ParseArguments(argv, &refusal);
  if (!args.ok()) {
    // A bad value's line says what the option takes; the usage follows a usage error only.
    std::cerr << "tunnelsight: usage error: " << args.status().message() << "\n"
              << (refusal == ts::cmdline::Refusal::kUsage ? ts::cli::UsageText() : "");
    return 2;
  }
  if (args->help) {
    std::cout << ts::cli::UsageText(args->command);
    return 0;
  }
  ts::Status status;
  if (args->server) {
    // ParseArguments lets only the commands that have a remote form through with --server.
    std::string token = args->token.value_or("");
    if (!args->token) {
      if (const char* env = std::getenv("TUNNELSIGHT_TOKEN")) token = env;
    }
    auto source = ts::cli::ClientSource::Remote(*args->server, token, args->tls);
    if (ts::cli::IsStoreCommand(args->command)) {
      status = ts::cli::RunRemoteWrite(*args, *source, std::cout, std::cerr, ::isatty(STDERR_FILENO) == 1);
    } else if (ts::cli::IsLiveCommand(args->command)) {
      status = ts::cli::RunLiveCommand(*args, *source, std::cout, std::cerr);
    } else {
      status = RunQuestion(*args, *source);
    }
    if (status.code() == ts::StatusCode::kPermissionDenied && token.empty()) {
      status = ts::Status(status.code(), status.message() + " (give one with --token TOKEN or TUNNELSIGHT_TOKEN)");
    }
  } else {
    status = RunLocal(*args);
  }
  if (!status.ok()) {
    std::cerr << "tunnelsight: error: " << status.message() << "\n";
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return Run(std::vector<std::string>(argv + 1, argv + argc));
  } catch (const std::exception& e) {
    std::cerr << "tunnelsight: internal error: " << e.what() << "\n";
    return 1;
  }
}
