// The dashboard server (quad/monitor/dashboard_server.h): what it says of the address it is
// told to listen on; which write requests its token lets through (dashboard_token.h).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "quad/monitor/dashboard_server.h"
#include "quad/monitor/dashboard_token.h"

namespace quad {
namespace {

TEST(DashboardExposure, LoopbackAddressesExposeNothing) {
  EXPECT_EQ(dashboard_exposure("127.0.0.1", 8080), "");
  EXPECT_EQ(dashboard_exposure("127.1.2.3", 8080), "");
  EXPECT_EQ(dashboard_exposure("localhost", 8080), "");
  EXPECT_EQ(dashboard_exposure("::1", 8080), "");
}

TEST(DashboardExposure, AnyOtherAddressIsNamedWithWhatItShows) {
  const std::string all = dashboard_exposure("0.0.0.0", 8080);
  EXPECT_NE(all.find("0.0.0.0:8080"), std::string::npos) << all;
  EXPECT_NE(all.find("every network of this machine"), std::string::npos) << all;
  EXPECT_NE(all.find("without a password"), std::string::npos) << all;
  const std::string one = dashboard_exposure("198.18.0.1", 9000);
  EXPECT_NE(one.find("198.18.0.1:9000"), std::string::npos) << one;
  EXPECT_NE(one.find("the network of 198.18.0.1"), std::string::npos) << one;
}

}  // namespace
}  // namespace quad

namespace quad {
namespace {

// Writes (POST /api/...) need the token as a bearer credential, from the page's own origin.
const std::string kToken(64, 'a');

TEST(DashboardWrites, NeedTheTokenAsABearerCredential) {
  EXPECT_EQ(write_refusal(kToken, "Bearer " + kToken, "", "localhost:8080"), 0);
  EXPECT_EQ(write_refusal(kToken, "", "", "localhost:8080"), 401);
  EXPECT_EQ(write_refusal(kToken, "Bearer " + std::string(64, 'b'), "", "localhost:8080"), 401);
  EXPECT_EQ(write_refusal(kToken, "Bearer " + kToken.substr(1), "", "localhost:8080"), 401);
  EXPECT_EQ(write_refusal(kToken, "Basic " + kToken, "", "localhost:8080"), 401);
  EXPECT_EQ(write_refusal(kToken, kToken, "", "localhost:8080"), 401);
}

TEST(DashboardWrites, FromAnotherPageAreRefusedEvenWithTheToken) {
  EXPECT_EQ(write_refusal(kToken, "Bearer " + kToken, "http://localhost:8080", "localhost:8080"),
            0);
  EXPECT_EQ(write_refusal(kToken, "Bearer " + kToken, "http://evil.example", "localhost:8080"),
            403);
  EXPECT_EQ(write_refusal(kToken, "Bearer " + kToken, "http://localhost:9090", "localhost:8080"),
            403);
  EXPECT_EQ(write_refusal(kToken, "Bearer " + kToken, "null", "localhost:8080"), 403);
}

TEST(DashboardWrites, AreOffWithoutAToken) {
  EXPECT_EQ(write_refusal("", "Bearer ", "", "localhost:8080"), 403);
  EXPECT_EQ(write_refusal("", "", "", "localhost:8080"), 403);
}

// Against DNS rebinding: a page of another site whose name is made to resolve to this
// address sends its own name as Host; IP literals cannot be rebound.
TEST(DashboardHost, IpLiteralsLocalhostAndTheGivenNamesPassAndNoOtherName) {
  const std::vector<std::string> names = {"pilot-box", "Ground.Example.org"};
  for (const char* ok : {"127.0.0.1", "127.0.0.1:8080", "198.18.0.7:80", "[::1]:8080", "[::1]",
                         "localhost", "LocalHost:8080", "app.localhost:9", "pilot-box",
                         "pilot-box:8080", "ground.example.org", ""})
    EXPECT_TRUE(host_allowed(ok, names)) << ok;
  for (const char* bad : {"attacker.example", "attacker.example:8080", "localhost.attacker.example",
                          "pilot-box.attacker.example", "127.0.0.1.nip.io", "[::1", "[nothost]:80",
                          "localhost:80x", "localhost:", "pilot-box:8080:1"})
    EXPECT_FALSE(host_allowed(bad, names)) << bad;
  EXPECT_FALSE(host_allowed("pilot-box", {}));  // a name passes only when given
}

TEST(DashboardToken, Is64HexDigitsNewEachTimeAndKeptPrivate) {
  const std::string a = make_dashboard_token(), b = make_dashboard_token();
  EXPECT_EQ(a.size(), 64u);
  EXPECT_EQ(a.find_first_not_of("0123456789abcdef"), std::string::npos) << a;
  EXPECT_NE(a, b);
  EXPECT_TRUE(same_token(a, a));
  EXPECT_FALSE(same_token(b, a));
  EXPECT_FALSE(same_token("", ""));  // no secret: nothing matches
  const auto path =
      std::filesystem::temp_directory_path() / ("dashboard_token_" + std::to_string(::getpid()));
  { std::ofstream(path) << "old"; }
  std::filesystem::permissions(path, std::filesystem::perms::all);  // 0777 before
  write_dashboard_token(path, a);
  EXPECT_EQ(read_dashboard_token(path), a);
  EXPECT_EQ(std::filesystem::status(path).permissions() & std::filesystem::perms::all,
            std::filesystem::perms::owner_read | std::filesystem::perms::owner_write);
  std::filesystem::remove(path);
  EXPECT_THROW(read_dashboard_token(path), std::runtime_error);
}

}  // namespace
}  // namespace quad
