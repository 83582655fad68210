// `tunnelsight --db FILE backup OUT [--force]` and `tunnelsight --db FILE restore BACKUP`: a
// consistent copy of a database while a server serves it, and putting one back (docs/cli.md,
// "Backup and restore"; the store's side: ts/store/backup.h). Both run on the file without opening
// it as a store: a backup neither migrates nor creates the database, a restore does not start on
// the file it replaces. Each writes what it did to `out`; an error is a Status naming the file.
#pragma once

#include <ostream>
#include <string_view>

#include "arguments.h"
#include "ts/status.h"

namespace ts::cli {

bool IsBackupCommand(std::string_view command);
// REQUIRES: IsBackupCommand(args.command) and args.db.
Status RunBackupCommand(const Arguments& args, std::ostream& out);

}  // namespace ts::cli
