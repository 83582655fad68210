#include "writes.h"

#include "ts/import/bundle_source.h"
#include "ts/proto/envelope.h"
#include "ts/service/convert.h"

namespace ts::service {
namespace {

v1::Envelope Error(const Status& e) { return proto::MakeErrorReply(0, e); }

void ReplaceAll(std::string& text, const std::string& from, const std::string& to) {
  if (from.empty()) return;
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) {
    text.replace(at, from.size(), to);
  }
}

// The importer names files by their path on the server; the client knows them by their path in
// the bundle it sent ("readings.csv:6: column TC_214_B: ..."), and the server's folders are none of
// its business.
Status InBundleTerms(const Status& status, const std::filesystem::path& dir) {
  std::string message = status.message();
  ReplaceAll(message, dir.string() + "/", "");
  ReplaceAll(message, dir.string(), "the uploaded bundle");
  return Status(status.code(), message);
}

}  // namespace

auth::Action ActionOf(const v1::Envelope& request) {
  switch (request.body_case()) {
    case v1::Envelope::kBeginUploadRequest:
    case v1::Envelope::kUploadChunkRequest:
      return auth::Action::kUpload;
    case v1::Envelope::kImportRequest:
      return request.import_request().replace() ? auth::Action::kReplace : auth::Action::kImport;
    case v1::Envelope::kDeleteRequest:
      return auth::Action::kDelete;
    case v1::Envelope::kCreateLiveRequest:
    case v1::Envelope::kAppendRowsRequest:
    case v1::Envelope::kCloseLiveRequest:
      return auth::Action::kRecordLive;
    default:
      return auth::Action::kRead;
  }
}

Writes::Writes(store::ExperimentStore& store, ExperimentCache& cache, FieldModelCache& models, WriteOptions options)
    : store_(store), cache_(cache), models_(models), options_(std::move(options)) {
  // At start, not at the first upload: what a killed server left goes now (upload_store.h).
  (void)UploadStore::RemoveStale(options_.upload_parent);
}

Result<UploadStore*> Writes::Uploads() {
  ts::MutexLock lock(uploads_mu_);
  if (!uploads_) {
    auto made = UploadStore::Create(options_.upload_parent, options_.limits, options_.clock);
    if (!made.ok()) return Status::IoError("the server cannot take uploads: " + made.status().message());
    uploads_ = std::move(made).value();
  }
  return uploads_.get();
}

UploadStore* Writes::uploads() {
  auto u = Uploads();
  return u.ok() ? *u : nullptr;
}

v1::Envelope Writes::BeginUpload(const v1::BeginUploadRequest& request, const RequestContext& context) {
  auto uploads = Uploads();
  if (!uploads.ok()) return proto::MakeErrorReply(0, uploads.status());
  auto id = (*uploads)->Begin(context.token_id, request.total_bytes());
  if (!id.ok()) return Error(id.status());
  v1::Envelope reply;
  reply.mutable_begin_upload_reply()->set_upload_id(id.value());
  return reply;
}

v1::Envelope Writes::UploadChunk(const v1::UploadChunkRequest& request, const RequestContext& context) {
  auto uploads = Uploads();
  if (!uploads.ok()) return proto::MakeErrorReply(0, uploads.status());
  auto held = (*uploads)->Append(context.token_id, request.upload_id(), request.path(), request.offset(), request.data());
  if (!held.ok()) return Error(held.status());
  v1::Envelope reply;
  reply.mutable_upload_chunk_reply()->set_received_bytes(held.value());
  return reply;
}

v1::Envelope Writes::Import(const v1::ImportRequest& request, const RequestContext& context) {
  auto uploads = Uploads();
  if (!uploads.ok()) return proto::MakeErrorReply(0, uploads.status());
  auto taken = (*uploads)->Take(context.token_id, request.upload_id());
  if (!taken.ok()) return Error(taken.status());
  // The files go when `upload` does, whatever the outcome: a bad bundle is sent again, fixed.
  // Declared before `source`, so the folder goes after the files are closed.
  const FinishedUpload upload = std::move(taken).value();
  // Streamed into the store a batch of rows at a time: the server never holds the bundle whole.
  auto source = import::BundleSource::Open(upload.dir());
  if (!source.ok()) return proto::MakeErrorReply(0, InBundleTerms(source.status(), upload.dir()), "upload_id");

  auto stored = Store(**source, upload.dir(), request.replace());
  if (!stored.ok()) return Error(stored.status());
  const store::ImportedExperiment& imported = stored.value();
  auto list = store_.List();
  if (!list.ok()) return proto::MakeErrorReply(0, list.status());
  v1::Envelope reply;
  v1::ImportReply* out = reply.mutable_import_reply();
  for (const auto& summary : *list) {
    if (summary.name == imported.name) *out->mutable_experiment() = ToProto(summary);
  }
  if (imported.replaced) out->add_notes("replaced the experiment '" + imported.name + "' stored before");
  return reply;
}

Result<store::ImportedExperiment> Writes::Store(import::BundleSource& source, const std::filesystem::path& dir,
                                                bool replace) {
  const std::string& name = source.info().name;
  ts::MutexLock lock(store_mu_);
  auto stored = store_.ImportFrom(source, replace ? store::IfExists::kReplace : store::IfExists::kRefuse);
  if (!stored.ok() && source.failed()) return InBundleTerms(stored.status(), dir).WithField("upload_id");
  if (stored.status().code() == StatusCode::kAlreadyExists) {
    return Status::AlreadyExists(
        stored.status().message() + "; import with replace (a token of role admin) to replace it", "replace");
  }
  if (!stored.ok()) return (stored.status());
  Forget(name);
  return std::move(stored).value();
}

v1::Envelope Writes::Delete(const v1::DeleteRequest& request) {
  const std::string& name = request.experiment();
  if (name.empty()) return proto::MakeErrorReply(0, Status::InvalidArgument("the request names no experiment"), "experiment");
  {
    ts::MutexLock lock(store_mu_);
    Status s = store_.Delete(name);
    if (!s.ok()) return proto::MakeErrorReply(0, s, s.code() == StatusCode::kNotFound ? "experiment" : "");
    Forget(name);
  }
  v1::Envelope reply;
  reply.mutable_delete_reply();
  return reply;
}

void Writes::Forget(const std::string& name) {
  // After the store: a request that loads the experiment from now on sees the store's new state.
  cache_.Erase(name);
  models_.Erase(name);
  if (options_.changed) options_.changed(name);
}

}  // namespace ts::service
