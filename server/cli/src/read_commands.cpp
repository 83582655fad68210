#include "read_commands.h"

#include "catalog_output.h"
#include "science_output.h"

namespace ts::cli {
namespace {

// Asks `question` of `ask` and prints the answer with `print`.
template <typename Question, typename Ask, typename Print>
Status Answer(Result<Question> question, Ask&& ask, Print&& print) {
  if (!question.ok()) return question.status();
  auto answer = ask(*question);
  if (!answer.ok()) return answer.status();
  print(*question, *answer);
  return Status::Ok();
}

}  // namespace

bool IsReadCommand(std::string_view c) {
  return c == "list" || c == "info" || c == "probe" || c == "visibility" || c == "dose" || c == "sweep" ||
         c == "series";
}

Status RunReadCommand(const Arguments& args, DataSource& source, std::ostream& out) {
  const bool json = args.flags.count("json") > 0;
  const std::string& c = args.command;
  if (c == "list") {
    auto list = source.List();
    if (!list.ok()) return list.status();
    PrintList(*list, source.Where(), json, out);
    return Status::Ok();
  }
  if (c == "info") {
    auto description = source.Describe(args.positional.at(0));
    if (!description.ok()) return description.status();
    PrintInfo(*description, json, out);
    return Status::Ok();
  }
  if (c == "probe") {
    return Answer(
        ProbeQuestionFrom(args), [&](const ProbeQuestion& q) { return source.Probe(q); },
        [&](const ProbeQuestion& q, const ProbeAnswer& v) { PrintProbe(q, v, json, out); });
  }
  if (c == "visibility") {
    return Answer(
        VisibilityQuestionFrom(args), [&](const VisibilityQuestion& q) { return source.Visibility(q); },
        [&](const VisibilityQuestion& q, const OnData<core::VisibilityAnswer>& v) {
          PrintVisibility(q, v.answer, v.live, json, out);
        });
  }
  if (c == "dose") {
    return Answer(
        DoseQuestionFrom(args), [&](const DoseQuestion& q) { return source.Dose(q); },
        [&](const DoseQuestion& q, const OnData<core::DoseAnswer>& d) { PrintDose(q, d.answer, d.live, json, out); });
  }
  if (c == "sweep") {
    return Answer(
        SweepQuestionFrom(args), [&](const SweepQuestion& q) { return source.Sweep(q); },
        [&](const SweepQuestion& q, const OnData<core::SweepAnswer>& s) {
          PrintSweep(q, s.answer, s.live, json, out);
        });
  }
  return Answer(
      Result<SeriesQuestion>(SeriesQuestionFrom(args)), [&](const SeriesQuestion& q) { return source.Series(q); },
      [&](const SeriesQuestion& q, const core::Sensor& s) { PrintSeries(q, s, json, out); });
}

}  // namespace ts::cli
