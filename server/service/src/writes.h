// The write requests of the service (proto/README.md, "Writes"): BeginUpload and UploadChunk fill
// the upload store, Import streams a finished upload into the store in one transaction with the
// bundle reader the CLI's local import uses (import::BundleSource: one batch of rows held at a
// time, never the bundle), Delete removes an experiment. After a change
// the experiment and field-model caches forget the experiment and `changed` is told, so that no
// stale frame or answer is served. Permissions are checked by the caller (Service) beforehand.
//
// Internal to ts_service. Thread-safety: every method may be called from any thread; imports and
// deletes run one at a time. The store and caches must outlive this object.
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <string>

#include "ts/auth/access.h"
#include "ts/import/bundle_source.h"
#include "ts/mutex.h"
#include "ts/service/experiment_cache.h"
#include "ts/service/field_model_cache.h"
#include "ts/service/request_context.h"
#include "ts/service/upload_limits.h"
#include "ts/service/upload_store.h"
#include "ts/store/experiment_store.h"
#include "tunnelsight.pb.h"

namespace ts::service {

namespace v1 = ::tunnelsight::v1;

// What `request` does, as far as permissions go: the four writes (Import with replace is kReplace),
// and kRead for every other body.
auth::Action ActionOf(const v1::Envelope& request);

struct WriteOptions {
  std::filesystem::path upload_parent;  // where the private upload directory is made ("" = system temp dir)
  UploadLimits limits;
  UploadStore::Clock clock;                              // empty: steady_clock
  std::function<void(const std::string& name)> changed;  // empty: nobody else to tell
};

class Writes {
 public:
  Writes(store::ExperimentStore& store, ExperimentCache& cache, FieldModelCache& models, WriteOptions options);
  Writes(const Writes&) = delete;
  Writes& operator=(const Writes&) = delete;

  // Each returns the reply body (or an ErrorReply), request_id left 0.
  v1::Envelope BeginUpload(const v1::BeginUploadRequest& request, const RequestContext& context);
  v1::Envelope UploadChunk(const v1::UploadChunkRequest& request, const RequestContext& context);
  v1::Envelope Import(const v1::ImportRequest& request, const RequestContext& context);
  v1::Envelope Delete(const v1::DeleteRequest& request);

  // The upload store, made on first use. nullptr when it cannot be made (see UploadStore::Create).
  UploadStore* uploads();

 private:
  // The upload store, or the error to answer with.
  Result<UploadStore*> Uploads();
  // Stores the bundle `source` reads from upload folder `dir` (replacing one of the same name when
  // `replace`); the bundle's errors in its own terms (InBundleTerms), naming upload_id.
  Result<store::ImportedExperiment> Store(import::BundleSource& source, const std::filesystem::path& dir, bool replace);
  void Forget(const std::string& name);

  store::ExperimentStore& store_;
  ExperimentCache& cache_;
  FieldModelCache& models_;
  WriteOptions options_;
  ts::Mutex uploads_mu_;
  std::unique_ptr<UploadStore> uploads_;  // guarded by uploads_mu_ until made, then fixed
  ts::Mutex store_mu_;                    // one import or delete at a time
};

}  // namespace ts::service
