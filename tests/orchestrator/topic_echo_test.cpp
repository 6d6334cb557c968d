// orchestrator/topic_echo.hpp: the run's topics, and the echo options checked against the run.
#include "orchestrator/topic_echo.hpp"

#include <gtest/gtest.h>

#include <set>
#include <stdexcept>
#include <string>

#include "idl/topic_names.hpp"

namespace swarm::orchestrator {
namespace {

TEST(TopicEcho, ListsEveryTopicOfTheRunOnce) {
  std::set<std::string> names;
  for (const TopicInfo& t : RunTopics()) names.insert(t.name);
  EXPECT_EQ(names, (std::set<std::string>{wire::kWorldStateTopic, wire::kAgentStateTopic,
                                          wire::kCommandTopic, wire::kExperienceTopic,
                                          wire::kPolicyTopic, wire::kRunControlTopic}));
  EXPECT_TRUE(FindTopic(wire::kCommandTopic).per_robot);
  EXPECT_FALSE(FindTopic(wire::kWorldStateTopic).per_robot);
}

TEST(TopicEcho, AMisspeltTopicGetsTheClosestOne) {
  try {
    FindTopic("swarm/comand");
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean swarm/command?"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(FindTopic("tf"), std::invalid_argument);
}

TEST(TopicEcho, OptionsMustFitTheRun) {
  EchoOptions o;
  EXPECT_NO_THROW(CheckEchoOptions(o, 4, false, wire::kWorldStateTopic));
  o.robot = 4;  // robots 0..3
  EXPECT_THROW(CheckEchoOptions(o, 4, false, wire::kWorldStateTopic), std::invalid_argument);
  o.robot = 3;
  EXPECT_NO_THROW(CheckEchoOptions(o, 4, false, wire::kAgentStateTopic));
  EXPECT_THROW(CheckEchoOptions(o, 4, false, wire::kPolicyTopic), std::invalid_argument);
  o.robot.reset();
  EXPECT_THROW(CheckEchoOptions(o, 4, true, wire::kWorldStateTopic), std::invalid_argument);
  o.secure = true;
  EXPECT_NO_THROW(CheckEchoOptions(o, 4, true, wire::kWorldStateTopic));
  EXPECT_THROW(CheckEchoOptions(o, 4, false, wire::kWorldStateTopic), std::invalid_argument);
}

}  // namespace
}  // namespace swarm::orchestrator
