// Backups of a database a real server serves (docs/store.md, "Backup and restore"): the server
// (ts::server::Server, as main starts it) on 127.0.0.1:0 streams scenes to 32 clients while a
// writer uploads and imports bundles through it, and the `tunnelsight backup` binary copies the
// database mid-way. The copy passes integrity_check and holds every experiment committed before
// the backup began, with the values of its bundle. Then the CLI's refusals beside the running
// server, and a restore once it has stopped.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "ts/client/client.h"
#include "ts/client/scene_client.h"
#include "ts/import/bundle.h"
#include "ts/server/server.h"
#include "ts/store/experiment_store.h"
#include "ts/testing/child_process.h"
#include "ts/testing/same_experiment.h"
#include "ts/testing/temp_dir.h"

namespace ts::testing {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

constexpr const char* kWriteToken = "backup-write-token-0123456789";
constexpr int kViewers = 32;

const fs::path kMemorial = fs::path(TS_SAMPLES_DIR) / "memorial-615b";
const fs::path kLinear = fs::path(TS_TEST_DATA_DIR) / "linear-tunnel";

Result<auth::Grant> Tokens(std::string_view token) {
  if (token.empty()) return auth::Grant{auth::Role::kRead, ""};
  if (token == kWriteToken) return auth::Grant{auth::Role::kWrite, "backup-test"};
  return Status::PermissionDenied("the token is not valid");
}

bool Contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// A copy of `bundle` in `dir`/`name` whose experiment is called `name`.
fs::path RenamedBundle(const fs::path& bundle, const fs::path& dir, const std::string& name) {
  const fs::path out = dir / name;
  fs::create_directories(out);
  for (const auto& file : fs::directory_iterator(bundle)) {
    if (file.path().extension() != ".csv" && file.path().filename() != "experiment.toml") continue;
    std::string text = ReadAll(file.path());
    if (file.path().filename() == "experiment.toml") {
      const std::size_t at = text.find("\nname = \"");
      const std::size_t end = text.find('"', at + 9);
      text.replace(at + 9, end - at - 9, name);
    }
    WriteAll(out / file.path().filename(), text);
  }
  return out;
}

ProgramRun Cli(const fs::path& dir, std::vector<std::string> args) {
  args.insert(args.begin(), TS_CLI_BIN);
  return RunToEnd(args, dir / "cli-stderr", 30s);
}

class BackupUnderLoadTest : public ::testing::Test {
 protected:
  void SetUp() override {
    auto sample = import::ReadBundle(kMemorial);
    ASSERT_TRUE(sample.ok()) << sample.status().ToString();
    {
      auto store = store::ExperimentStore::Open(db());
      ASSERT_TRUE(store.ok()) << store.status().ToString();
      ASSERT_TRUE((*store)->Import(*sample).ok());
    }
    StartServer();
  }
  void StartServer() {
    server::ServerConfig config;
    config.db_file = db();
    config.port = 0;
    config.worker_threads = 2;
    config.session.authenticate = Tokens;
    config.session.log = [](const std::string&) {};
    auto started = server::Server::Start(std::move(config));
    ASSERT_TRUE(started.ok()) << started.status().ToString();
    server_ = std::move(started).value();
  }
  fs::path db() const { return dir_.path() / "experiments.db"; }
  fs::path copy() const { return dir_.path() / "copy.db"; }

  TempDir dir_{"backup-load"};
  std::unique_ptr<server::Server> server_;
};

TEST_F(BackupUnderLoadTest, ACopyTakenDuringStreamsAndAnImportHoldsEveryExperimentCommittedBefore) {
  // 32 viewers, each playing a scene of its own on a loop; each drains its keyframes on a thread.
  std::atomic<bool> stop{false};
  std::vector<std::unique_ptr<client::SceneClient>> viewers;
  std::vector<std::atomic<int>> keyframes(kViewers);
  for (int i = 0; i < kViewers; ++i) {
    auto c = client::SceneClient::Connect("127.0.0.1", server_->port());
    ASSERT_TRUE(c.ok()) << c.status().ToString();
    client::SceneSpec spec;
    spec.experiment = "memorial-615b";
    spec.nx = 16;
    spec.ny = 4;
    spec.nz = 4;
    auto scene = (*c)->OpenScene(spec, 25.0 * i);
    ASSERT_TRUE(scene.ok()) << scene.status().ToString();
    for (const auto& command :
         {client::PlaybackCommand::Loop(true), client::PlaybackCommand::Speed(16), client::PlaybackCommand::Play()}) {
      auto played = (*c)->Playback(scene->scene_id, command);
      ASSERT_TRUE(played.ok()) << played.status().ToString();
    }
    viewers.push_back(std::move(c).value());
  }
  std::vector<std::thread> drains;
  for (int i = 0; i < kViewers; ++i) {
    drains.emplace_back([&, i] {
      while (!stop) {
        if (viewers[i]->NextKeyframe(50ms)) ++keyframes[i];
      }
    });
  }

  // The writer: upload and import one bundle after another through the server, each under a name
  // of its own, remembering the ones whose import was acknowledged.
  std::mutex mu;
  std::vector<std::pair<std::string, fs::path>> committed;  // guarded by mu: name, bundle
  std::atomic<int> import_failures{0};
  const fs::path bundles = dir_.path() / "bundles";
  std::thread writer([&] {
    client::ConnectOptions options;
    options.token = kWriteToken;
    auto c = client::Client::Connect("127.0.0.1", server_->port(), options);
    if (!c.ok()) {
      ++import_failures;
      return;
    }
    for (int i = 0; !stop && i < 200; ++i) {
      const fs::path source = i % 2 == 0 ? kMemorial : kLinear;
      const std::string name = "import-" + std::to_string(i);
      auto imported = (*c)->ImportBundle(RenamedBundle(source, bundles, name), false);
      if (!imported.ok()) {
        ++import_failures;
        continue;
      }
      std::lock_guard lock(mu);
      committed.emplace_back(name, source);
    }
  });
  auto committed_count = [&] {
    std::lock_guard lock(mu);
    return committed.size();
  };
  const auto deadline = std::chrono::steady_clock::now() + 20s;
  while (committed_count() < 3 && std::chrono::steady_clock::now() < deadline) std::this_thread::sleep_for(5ms);

  std::vector<std::pair<std::string, fs::path>> before;
  {
    std::lock_guard lock(mu);
    before = committed;
  }
  const auto started = std::chrono::steady_clock::now();
  // The form docs/operations.md gives (--db after the command; before it works as well).
  const ProgramRun backup = Cli(dir_.path(), {"backup", "--db", db().string(), copy().string()});
  const double backup_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  const std::size_t at_end = committed_count();
  // Imports and streams go on after it.
  while (committed_count() < at_end + 2 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(5ms);
  stop = true;
  writer.join();
  for (auto& t : drains) t.join();

  ASSERT_EQ(backup.exit_code, 0) << backup.out << backup.err;
  EXPECT_TRUE(Contains(backup.out, "integrity_check: ok")) << backup.out;
  EXPECT_EQ(import_failures, 0);
  ASSERT_GE(before.size(), 3u);
  EXPECT_GE(committed_count(), at_end + 2) << "the imports stopped";
  for (int i = 0; i < kViewers; ++i) EXPECT_GT(keyframes[i], 0) << "viewer " << i;
  std::cout << "[backup-under-load] " << kViewers << " viewers, " << before.size() << " imports before the backup, "
            << at_end - before.size() << " while the CLI ran (" << backup_s
            << " s):" << backup.out.substr(backup.out.find("': ") + 2);

  // The copy: whole, and each experiment committed before the backup with its bundle's values.
  auto store = store::ExperimentStore::Open(copy());
  ASSERT_TRUE(store.ok()) << store.status().ToString();
  EXPECT_FALSE((*store)->migration_backup().has_value());
  auto listed = (*store)->List();
  ASSERT_TRUE(listed.ok());
  EXPECT_GE(listed->size(), before.size() + 1);
  EXPECT_LE(listed->size(), at_end + 1);
  before.emplace_back("memorial-615b", kMemorial);
  for (const auto& [name, bundle] : before) {
    SCOPED_TRACE(name);
    auto expected = import::ReadBundle(bundle);
    ASSERT_TRUE(expected.ok());
    expected->info.name = name;
    auto loaded = (*store)->Load(name);
    ASSERT_TRUE(loaded.ok()) << loaded.status().ToString();
    ExpectSameExperiment(*expected, *loaded);
  }
  for (const auto& summary : *listed) EXPECT_TRUE((*store)->Load(summary.name).ok()) << summary.name;
}

TEST_F(BackupUnderLoadTest, TheCliRefusesAnExistingCopyAndARestoreWhileTheServerRuns) {
  const ProgramRun first = Cli(dir_.path(), {"--db", db().string(), "backup", copy().string()});
  ASSERT_EQ(first.exit_code, 0) << first.err;
  EXPECT_TRUE(Contains(first.out, "backed up '" + db().string() + "' to '" + copy().string() + "': 1 experiments"))
      << first.out;
  const ProgramRun again = Cli(dir_.path(), {"--db", db().string(), "backup", copy().string()});
  EXPECT_EQ(again.exit_code, 1);
  EXPECT_EQ(again.err,
            "tunnelsight: error: '" + copy().string() + "' exists: give another file (--force replaces it)\n");
  const ProgramRun forced = Cli(dir_.path(), {"--db", db().string(), "backup", copy().string(), "--force"});
  EXPECT_EQ(forced.exit_code, 0) << forced.err;

  const ProgramRun refused = Cli(dir_.path(), {"--db", db().string(), "restore", copy().string()});
  EXPECT_EQ(refused.exit_code, 1);
  EXPECT_TRUE(Contains(refused.err, "cannot restore into '" + db().string() + "' while a tunnelsight-server serves it"))
      << refused.err;
  EXPECT_FALSE(fs::exists(dir_.path() / "experiments.db.before-restore"));
}

TEST_F(BackupUnderLoadTest, ARestoreOnceTheServerStoppedIsWhatTheNextServerServes) {
  ASSERT_EQ(Cli(dir_.path(), {"--db", db().string(), "backup", copy().string()}).exit_code, 0);
  {
    client::ConnectOptions options;
    options.token = kWriteToken;
    auto c = client::Client::Connect("127.0.0.1", server_->port(), options);
    ASSERT_TRUE(c.ok());
    ASSERT_TRUE((*c)->ImportBundle(kLinear, false).ok());  // after the backup: gone once restored
  }
  server_.reset();
  const ProgramRun restored = Cli(dir_.path(), {"--db", db().string(), "restore", copy().string()});
  ASSERT_EQ(restored.exit_code, 0) << restored.err;
  EXPECT_TRUE(Contains(restored.out, "the database it replaced is kept as '" + db().string() + ".before-restore'"))
      << restored.out;
  StartServer();
  auto c = client::Client::Connect("127.0.0.1", server_->port());
  ASSERT_TRUE(c.ok());
  auto list = (*c)->ListExperiments();
  ASSERT_TRUE(list.ok());
  ASSERT_EQ(list->size(), 1u);
  EXPECT_EQ(list->front().name, "memorial-615b");
}

}  // namespace
}  // namespace ts::testing
