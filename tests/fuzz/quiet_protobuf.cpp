// libFuzzer's initialisation hook for the targets that parse protobuf: mutated strings are mostly
// invalid UTF-8, and protobuf logs each one, which would flood the log and slow the run tenfold.
// A parse failure is still a failure (ParseFromArray returns false); only the message goes.
#include <google/protobuf/stubs/logging.h>

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  google::protobuf::SetLogHandler(nullptr);
  return 0;
}
