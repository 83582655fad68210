#include "backup_commands.h"

#include <string>

#include "text_format.h"
#include "ts/store/backup.h"

namespace ts::cli {
namespace {

Status RunBackup(const Arguments& args, std::ostream& out) {
  store::BackupOptions options;
  options.replace_existing = args.flags.count("force") > 0;
  auto report = store::Backup(*args.db, args.positional.at(0), options);
  if (!report.ok()) return report.status();
  out << "backed up '" << *args.db << "' to '" << report->file.string() << "': " << report->experiments
      << " experiments, " << report->bytes << " bytes (" << report->pages << " pages, schema version "
      << report->schema_version << ") in " << Fixed(report->seconds, 2) << " s; integrity_check: " << report->integrity
      << "\n";
  return Status::Ok();
}

Status RunRestore(const Arguments& args, std::ostream& out) {
  const std::string backup = args.positional.at(0);
  auto report = store::Restore(backup, *args.db);
  if (!report.ok()) return report.status();
  out << "restored '" << *args.db << "' from '" << backup << "': " << report->backup.experiments << " experiments, "
      << report->backup.bytes << " bytes, schema version " << report->backup.schema_version
      << "; integrity_check: ok\n";
  if (report->kept)
    out << "the database it replaced is kept as '" << report->kept->string() << "' (remove it when no longer needed)\n";
  return Status::Ok();
}

}  // namespace

bool IsBackupCommand(std::string_view command) { return command == "backup" || command == "restore"; }

Status RunBackupCommand(const Arguments& args, std::ostream& out) {
  if (args.command == "backup") return RunBackup(args, out);
  return RunRestore(args, out);
}

}  // namespace ts::cli
