#include "analysis_output.h"

namespace ts::cli {

Status WriteComparePlot(const client::CompareRequest&, const client::CompareResult&, double, const std::string& path) {
  return Status::Internal(path + ": the compare plot is not built yet");
}

}  // namespace ts::cli
