// The viewer tests' real server: a database made from the Memorial Tunnel sample in a fresh temp
// folder, and the tunnelsight-server child serving it on 127.0.0.1 (the port it announced).
// Header-only test helper; the child is stopped when the SampleServer goes.
#pragma once

#include <chrono>
#include <filesystem>
#include <memory>
#include <string>

#include "ts/core/experiment.h"
#include "ts/import/bundle.h"
#include "ts/status.h"
#include "ts/store/experiment_store.h"
#include "ts/testing/child_process.h"
#include "ts/testing/temp_dir.h"

namespace ts::viewer::testing {

inline constexpr const char* kSampleExperiment = "memorial-615b";

struct SampleServer {
  std::unique_ptr<ts::testing::TempDir> temp;
  core::Experiment experiment;  // as the bundle was read and stored
  ts::testing::ServerChild server;
  ~SampleServer() {
    if (server.process) (void)server.process->Terminate(std::chrono::seconds(10));
  }
};

// Imports the sample under a temp folder named after `name` and starts `server_binary` on it.
inline Result<std::unique_ptr<SampleServer>> StartSampleServer(const std::filesystem::path& server_binary,
                                                               const std::string& name) {
  auto out = std::make_unique<SampleServer>();
  out->temp = std::make_unique<ts::testing::TempDir>(name);
  auto experiment = import::ReadBundle(std::filesystem::path(TS_SAMPLES_DIR) / kSampleExperiment);
  if (!experiment.ok()) return experiment.status();
  out->experiment = *experiment;
  const std::filesystem::path db = out->temp->path() / "tunnelsight.db";
  {
    auto store = store::ExperimentStore::Open(db);
    if (!store.ok()) return store.status();
    TS_RETURN_IF_ERROR((*store)->Import(*experiment));
  }
  auto server = ts::testing::StartServer(server_binary, {"--db", db.string()}, out->temp->path() / "server-stderr.txt",
                                         std::chrono::seconds(20));
  if (!server.ok()) return server.status();
  out->server = std::move(*server);
  return out;
}

}  // namespace ts::viewer::testing
