// tunnelsight: the command-line tool. Exit status 0 on success, 1 on a user error (one line on
// stderr), 2 on a usage error.
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "arguments.h"
#include "local_commands.h"
#include "ts/store/experiment_store.h"

namespace {

int Run(const std::vector<std::string>& argv) {
  auto args = ts::cli::ParseArguments(argv);
  if (!args.ok()) {
    std::cerr << "tunnelsight: usage error: " << args.status().message() << "\n" << ts::cli::UsageText();
    return 2;
  }
  if (args->help) {
    std::cout << ts::cli::UsageText();
    return 0;
  }
  auto store = ts::store::ExperimentStore::Open(*args->db);
  if (!store.ok()) {
    std::cerr << "tunnelsight: error: " << store.status().message() << "\n";
    return 1;
  }
  ts::Status status = ts::cli::RunLocalCommand(*args, **store, std::cout);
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
