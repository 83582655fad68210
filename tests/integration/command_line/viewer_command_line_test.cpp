// tunnelsight-viewer's command line: 0 for --help, 1 for a user error (here a tour file that is not
// there, told before anything is connected), 2 for a refused line, always one line without the
// usage (issue 16).
#include <gtest/gtest.h>

#include "program_run.h"

namespace ts::testing {
namespace {

ProgramRun Viewer(std::vector<std::string> args) { return RunProgram(TS_VIEWER_BIN, std::move(args)); }

TEST(ViewerCommandLineTest, HelpListsTheOptionsAndExitsZero) {
  const ProgramRun run = Viewer({"--help"});
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_NE(run.out.find("usage: tunnelsight-viewer"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("--uncertainty-threshold PCT"), std::string::npos) << run.out;
}

TEST(ViewerCommandLineTest, ABadValueIsOneLineNamingTheRangeAndExitsTwo) {
  const ProgramRun run = Viewer({"--server", "127.0.0.1:1", "--ui-scale", "9"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.err, "tunnelsight-viewer: --ui-scale: '9' is not a content scale from 0.5 to 4 (--help lists the options)\n");
}

TEST(ViewerCommandLineTest, AServerThatIsNotHostPortIsRefusedInOneLine) {
  const ProgramRun run = Viewer({"--server", "nowhere"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_TRUE(OneLine(run.err)) << run.err;
  EXPECT_NE(run.err.find("--server: 'nowhere' is not HOST:PORT"), std::string::npos) << run.err;
}

TEST(ViewerCommandLineTest, AUsageErrorIsOneLineWithoutTheUsageToo) {
  const ProgramRun run = Viewer({"--server", "127.0.0.1:1", "--size"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.err, "tunnelsight-viewer: --size needs a value (--help lists the options)\n");
}

TEST(ViewerCommandLineTest, AMissingTourFileIsAUserErrorExitingOne) {
  TempDir dir("viewer-command-line");
  const ProgramRun run = Viewer({"--server", "127.0.0.1:1", "--offscreen", "--tour", (dir.path() / "none.json").string(),
                                 "--record", (dir.path() / "frames").string()});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_TRUE(OneLine(run.err)) << run.err;
}

}  // namespace
}  // namespace ts::testing
