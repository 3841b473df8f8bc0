// The dashboard server (quad/monitor/dashboard_server.h): what it says of the address it is
// told to listen on.
#include <gtest/gtest.h>

#include "quad/monitor/dashboard_server.h"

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
