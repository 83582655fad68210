// The local data source: answers from a database file, computed in this process by ts::core (the
// same calls the server makes). Borrows the store, which must outlive it. Not thread-safe.
#pragma once

#include "data_source.h"

namespace ts::cli {

class LocalSource final : public DataSource {
 public:
  // `db` names the file in messages.
  LocalSource(store::ExperimentStore& store, std::string db) : store_(store), db_(std::move(db)) {}

  std::string Where() const override { return "in " + db_; }
  Result<std::vector<store::ExperimentSummary>> List() override;
  Result<ExperimentDescription> Describe(const std::string& experiment) override;
  Result<ProbeAnswer> Probe(const ProbeQuestion& question) override;
  Result<core::VisibilityAnswer> Visibility(const VisibilityQuestion& question) override;
  Result<core::DoseAnswer> Dose(const DoseQuestion& question) override;
  Result<core::SweepAnswer> Sweep(const SweepQuestion& question) override;
  Result<core::Sensor> Series(const SeriesQuestion& question) override;

 private:
  store::ExperimentStore& store_;
  std::string db_;
};

// The description of a loaded experiment (what the server's metadata carries of it).
ExperimentDescription Describe(const core::Experiment& experiment);

}  // namespace ts::cli
