// `tunnelsight status`'s printer: the table and the --json text of a fixed ServerStatus, exactly.
#include <gtest/gtest.h>

#include <sstream>

#include "status_command.h"

namespace ts::cli {
namespace {

client::ServerStatus Fixed() {
  client::ServerStatus s;
  s.server_version = "tunnelsight-server/0.1.0";
  s.uptime_s = 3725.5;
  s.experiments = 4;
  s.connections = 3;
  s.requests_served = 9;
  s.scenes = 2;
  s.sessions = 1;
  s.live_experiments = 1;
  s.keyframes_sent = 40;
  s.frames_computed = 12;
  s.frame_cache_bytes = 3 << 20;
  s.frame_cache_lookups = 48;
  s.resident_bytes = std::uint64_t{85} << 20;
  s.requests = {{"get_metadata", "not_found", 1, 0.5}, {"list_experiments", "ok", 3, 1.25}};
  return s;
}

std::string Print(const client::ServerStatus& s, bool json) {
  std::ostringstream out;
  PrintStatus(s, "on 127.0.0.1:7420", json, out);
  return out.str();
}

TEST(StatusOutputTest, TableSaysEveryFactAndTheRequestsWithTheirMeanTime) {
  EXPECT_EQ(Print(Fixed(), false),
            "server       tunnelsight-server/0.1.0 on 127.0.0.1:7420\n"
            "uptime       1 h 02 min 05 s\n"
            "connections  3\n"
            "sessions     1\n"
            "scenes       2\n"
            "experiments  4 (1 live)\n"
            "keyframes    40 sent\n"
            "frames       12 computed of 48 looked up\n"
            "frame cache  3.0 MiB, hit rate 75.0 %\n"
            "memory       85.0 MiB resident\n"
            "\n"
            "KIND                     OUTCOME                   COUNT    MEAN_MS\n"
            "get_metadata             not_found                     1      0.500\n"
            "list_experiments         ok                            3      0.417\n");
}

TEST(StatusOutputTest, UnknownsAreDashesNotZeros) {
  client::ServerStatus s;
  s.server_version = "v";
  s.uptime_s = 12.25;
  const std::string text = Print(s, false);
  EXPECT_NE(text.find("uptime       12.2 s\n"), std::string::npos) << text;
  EXPECT_NE(text.find("connections  - (not counted)\n"), std::string::npos) << text;
  EXPECT_NE(text.find("frame cache  0 bytes, hit rate -\n"), std::string::npos) << text;
  EXPECT_NE(text.find("memory       - (unknown)\n"), std::string::npos) << text;
  EXPECT_NE(text.find("no requests answered yet\n"), std::string::npos) << text;
}

TEST(StatusOutputTest, JsonHasTheReplysFieldsAndTheHitRate) {
  EXPECT_EQ(Print(Fixed(), true),
            "{\"server_version\":\"tunnelsight-server/0.1.0\",\"uptime_s\":3725.5,\"connections\":3,\"sessions\":1,"
            "\"scenes\":2,\"experiments\":4,\"live_experiments\":1,\"requests_served\":9,\"keyframes_sent\":40,"
            "\"frames_computed\":12,\"frame_cache_bytes\":3145728,\"frame_cache_lookups\":48,"
            "\"frame_cache_hit_rate\":0.75,\"resident_bytes\":89128960,\"requests\":["
            "{\"kind\":\"get_metadata\",\"outcome\":\"not_found\",\"count\":1,\"total_ms\":0.5,\"mean_ms\":0.5},"
            "{\"kind\":\"list_experiments\",\"outcome\":\"ok\",\"count\":3,\"total_ms\":1.25,"
            "\"mean_ms\":0.4166666666666667}]}\n");
  client::ServerStatus empty;
  const std::string json = Print(empty, true);
  EXPECT_NE(json.find("\"connections\":null"), std::string::npos) << json;
  EXPECT_NE(json.find("\"frame_cache_hit_rate\":null"), std::string::npos) << json;
  EXPECT_NE(json.find("\"resident_bytes\":null"), std::string::npos) << json;
}

}  // namespace
}  // namespace ts::cli
