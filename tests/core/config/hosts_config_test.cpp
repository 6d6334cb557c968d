// The placement rules of `hosts:` (core/config/hosts_config.hpp) that cross fields.
#include "core/config/hosts_config.hpp"

#include <gtest/gtest.h>

#include <string>

namespace swarm::core::config {
namespace {

// h1 local, h2 over netns with robots 0-1, h3 over ssh with 2-3; world on h1.
HostsConfig Three() {
  HostsConfig h;
  h.world = "h1";
  h.machines = {{"h1", "10.231.0.1", HostLauncher::kLocal, "", {}},
                {"h2", "10.231.0.2", HostLauncher::kNetns, "ns2", {0, 1}},
                {"h3", "10.231.0.3", HostLauncher::kSsh, "me@m3", {2, 3}}};
  return h;
}

// The fields named by the issues, joined with "; ".
std::string Fields(const ConfigIssues& issues) {
  std::string out;
  for (const ConfigIssue& i : issues) {
    if (!out.empty()) out += "; ";
    out += i.field;
  }
  return out;
}

TEST(HostsConfig, ThreeHostsAndNoHostsAreValid) {
  EXPECT_TRUE(ValidateHosts(Three(), 4, 1).empty()) << Fields(ValidateHosts(Three(), 4, 1));
  EXPECT_TRUE(ValidateHosts(Three(), 4, 2).empty());
  EXPECT_TRUE(ValidateHosts(HostsConfig{}, 4, 1).empty());
  EXPECT_FALSE(IsMultiHost(HostsConfig{}));
  EXPECT_EQ(LocalHostIndex(Three()), 0);
  EXPECT_EQ(HostIndex(Three(), "h3"), 2);
  EXPECT_EQ(HostIndex(Three(), "h4"), -1);
}

TEST(HostsConfig, AddressesMustBeDottedUnicastIpv4) {
  for (const char* bad : {"10.231.0", "10.231.0.1.5", "256.1.1.1", "010.1.1.1", "10.1.1.x",
                          " 10.1.1.1", "0.1.2.3", "224.0.0.1", "255.255.255.255", ""}) {
    HostsConfig h = Three();
    h.machines[1].address = bad;
    EXPECT_EQ(Fields(ValidateHosts(h, 4, 1)), "hosts.machines[1].address") << bad;
  }
}

TEST(HostsConfig, AnAgentProcessMayNotSpanTwoHosts) {
  HostsConfig h = Three();
  h.machines[1].robots = {0, 1, 2};
  h.machines[2].robots = {3};
  EXPECT_TRUE(ValidateHosts(h, 4, 1).empty());
  EXPECT_TRUE(ValidateHosts(h, 4, 3).empty());  // processes 0-2 and 3
  EXPECT_EQ(Fields(ValidateHosts(h, 4, 2)), "hosts.machines[2].robots");  // 2-3 split
}

TEST(HostsConfig, TargetsFollowTheLauncher) {
  HostsConfig h = Three();
  h.machines[0].target.push_back('x');  // (not = "x": GCC 12 warns falsely, -Wrestrict)
  h.machines[2].target = "-oProxyCommand=evil";
  EXPECT_EQ(Fields(ValidateHosts(h, 4, 1)), "hosts.machines[0].target; hosts.machines[2].target");
}

}  // namespace
}  // namespace swarm::core::config
