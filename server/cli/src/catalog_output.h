// The printers of `list` and `info`: a readable table, or with `json` the contract of docs/cli.md.
// They take a store summary and an ExperimentDescription, whichever source produced them, so local
// and remote mode print the same. Pure functions of their arguments (they only write to `out`).
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "data_source.h"
#include "ts/store/experiment_store.h"

namespace ts::cli {

// `where` ("in FILE", "on HOST:PORT") completes "no experiments ..." for an empty list.
// A live experiment is marked: "(live)" after its title, "live": true in JSON; `info` adds its
// recording ("live": null for an ordinary experiment).
void PrintList(const std::vector<ListedExperiment>& list, const std::string& where, bool json, std::ostream& out);
void PrintInfo(const ExperimentDescription& description, bool json, std::ostream& out);

}  // namespace ts::cli
