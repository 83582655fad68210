// Fuzzes every request decoder of the service: the input, after a first byte that picks the
// connection's role (none, read, write, admin), is taken as a serialized tunnelsight.v1.Envelope
// and handed to a real service::Service over a real SQLite store in a temporary file, holding the
// sample experiment memorial-615b (imported once per process). Checks beyond "no crash": the reply
// carries the request's id, is a reply (never empty), and is never INTERNAL or UNSPECIFIED, which
// mean a bug in the server. Writes may delete the sample or leave uploads behind: after each input
// the store is put back to holding just the sample, and the upload clock moves on by more than the
// idle limit, so that every input meets the same state.
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "fuzz_support.h"
#include "ts/import/bundle.h"
#include "ts/proto/envelope.h"
#include "ts/service/service.h"
#include "ts/store/experiment_store.h"

namespace {

namespace v1 = ::tunnelsight::v1;
using ts::fuzz::Require;

constexpr char kSample[] = "memorial-615b";

struct World {
  std::unique_ptr<ts::store::ExperimentStore> store;
  ts::core::Experiment sample;
  std::unique_ptr<ts::service::Service> service;
  std::chrono::steady_clock::time_point now = std::chrono::steady_clock::now();

  World() {
    auto bundle = ts::import::ReadBundle(std::filesystem::path(TS_SAMPLES_DIR) / kSample);
    Require(bundle.ok(), "the sample does not read: " + bundle.status().ToString());
    sample = std::move(bundle).value();
    auto opened = ts::store::ExperimentStore::Open(ts::fuzz::ScratchDir() / "service.db");
    Require(opened.ok(), "the store does not open: " + opened.status().ToString());
    store = std::move(opened).value();
    Require(store->Import(sample).ok(), "the sample does not import");
    ts::service::ServiceOptions options;
    // Smaller than the server's default: a frame of the default 4 million cells takes seconds under
    // the sanitizers, and the size check is the same code at any limit.
    options.max_cells = 20'000;
    // Likewise sweeps: the server's ten million sub-steps take minutes under the sanitizers.
    options.max_sweep_steps = 400'000;
    options.upload_parent = ts::fuzz::ScratchDir();
    options.upload_clock = [this] { return now; };
    service = std::make_unique<ts::service::Service>(*store, std::move(options));
  }

  // Back to the state every input starts from: the sample alone, and no upload still alive.
  void Reset() {
    now += std::chrono::hours(1);
    auto list = store->List();
    Require(list.ok(), "the store does not list: " + list.status().ToString());
    bool has_sample = false;
    for (const auto& e : *list) {
      if (e.name == kSample) {
        has_sample = true;
      } else {
        Require(store->Delete(e.name).ok(), "an experiment cannot be deleted");
      }
    }
    if (!has_sample) {
      Require(store->Import(sample).ok(), "the sample does not import again");
      service->cache().Erase(kSample);
      service->models().Erase(kSample);
    }
  }
};

World& TheWorld() {
  static World world;
  return world;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  World& w = TheWorld();
  v1::Envelope request;
  if (!request.ParseFromArray(data + 1, static_cast<int>(size - 1))) return 0;
  ts::service::RequestContext context;
  context.role = static_cast<ts::auth::Role>(data[0] % 4);
  context.peer = "fuzz";
  context.token_id = data[0] & 4 ? "line1" : "";

  const v1::Envelope reply = w.service->Handle(request, context);
  Require(reply.request_id() == request.request_id(), "the reply does not carry the request's id");
  Require(reply.body_case() != v1::Envelope::BODY_NOT_SET, "the reply is empty");
  if (reply.has_error()) {
    const auto code = reply.error().code();
    Require(code != v1::ERROR_CODE_INTERNAL && code != v1::ERROR_CODE_UNSPECIFIED,
            "the service failed on " + std::string(ts::proto::KindName(request)) + ": " + reply.error().message());
  }
  w.Reset();
  return 0;
}
