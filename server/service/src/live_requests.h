// The live requests of the service (proto/README.md, "Live experiments"): CreateLive checks the
// bundle's experiment.toml and sensors.csv as an import would (their errors name the file, line and
// field) and stores the experiment live; AppendRows checks a batch against the experiment's columns
// (naming source:line:column) and hands it to the live book; CloseLive closes through the book.
// Permissions are checked by the caller (Service) beforehand.
//
// Internal to ts_service. Thread-safety: as the store and the book.
#pragma once

#include <filesystem>

#include "live_book.h"
#include "ts/store/experiment_store.h"
#include "tunnelsight.pb.h"

namespace ts::service {

// `scratch_parent`: where the two texts are written for the bundle reader (a private folder made
// and removed inside it); empty: the system's temporary directory. `book` learns of the new live name.
::tunnelsight::v1::Envelope AnswerCreateLive(const ::tunnelsight::v1::CreateLiveRequest& request,
                                             store::ExperimentStore& store, const std::filesystem::path& scratch_parent,
                                             LiveBook& book);
::tunnelsight::v1::Envelope AnswerAppendRows(const ::tunnelsight::v1::AppendRowsRequest& request, LiveBook& book);
::tunnelsight::v1::Envelope AnswerCloseLive(const ::tunnelsight::v1::CloseLiveRequest& request, LiveBook& book);

// What a reply computed from `experiment` says of its data (DataExtent), when the experiment is live.
::tunnelsight::v1::DataExtent ExtentOf(const core::Experiment& experiment);
// The latest experiment time a query's answer depends on (DataExtent.reaches_s): a probe's or
// visibility's time, a dose's last sub-step, a sweep's last departure plus its walk; 0 otherwise.
double LatestTimeAsked(const ::tunnelsight::v1::Envelope& request, const ::tunnelsight::v1::Envelope& answer);

}  // namespace ts::service
