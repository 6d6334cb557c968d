// The generated Cyclone configuration keeps every run on loopback, unicast, and sized.
#include "idl/cyclone_config.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "idl/domain_claim.hpp"
#include "idl/entities.hpp"

namespace swarm::wire {
namespace {

bool Has(const std::string& xml, const std::string& part) {
  return xml.find(part) != std::string::npos;
}

TEST(CycloneConfig, LoopbackUnicastOnly) {
  const std::string xml = MakeCycloneConfig({.participants = 6, .index_margin = 8});
  EXPECT_TRUE(Has(xml, "<NetworkInterface address=\"127.0.0.1\"/>"));
  EXPECT_TRUE(Has(xml, "<AllowMulticast>false</AllowMulticast>"));
  EXPECT_TRUE(Has(xml, "<Peer address=\"127.0.0.1\"/>"));
  EXPECT_TRUE(Has(xml, "<ParticipantIndex>auto</ParticipantIndex>"));
  EXPECT_TRUE(Has(xml, "<MaxAutoParticipantIndex>14</MaxAutoParticipantIndex>"));
  EXPECT_FALSE(Has(xml, "SPDPInterval"));  // small runs keep the fast defaults
}

// Without hosts the General and Discovery elements are the loopback ones, word for word.
TEST(CycloneConfig, OneHostRunKeepsExactlyTheLoopbackElements) {
  const std::string xml = MakeCycloneConfig({.participants = 6});
  EXPECT_EQ(xml.substr(0, xml.find("<Internal>")),
            "<CycloneDDS><Domain id=\"any\"><General><Interfaces>"
            "<NetworkInterface address=\"127.0.0.1\"/></Interfaces>"
            "<AllowMulticast>false</AllowMulticast>"
            "<MaxMessageSize>65000B</MaxMessageSize><FragmentSize>62000B</FragmentSize>"
            "</General><Discovery><ParticipantIndex>auto</ParticipantIndex>"
            "<MaxAutoParticipantIndex>14</MaxAutoParticipantIndex><Peers><Peer "
            "address=\"127.0.0.1\"/></Peers></Discovery>");
}

// A run on several hosts: the process's own host address, every host as a unicast peer, still
// no multicast and no loopback.
TEST(CycloneConfig, SeveralHostsBindTheHostAddressAndPeerEveryHost) {
  // Addresses of the kind the multi-host test gives its namespaces (they exist nowhere else);
  // only the XML text is built here, nothing binds them.
  const std::string interface_address = "10.231.0.2";
  const std::string xml =
      MakeCycloneConfig({.participants = 6,
                         .interface_address = interface_address,
                         .peers = {"10.231.0.1", "10.231.0.2", "10.231.0.3"}});
  EXPECT_TRUE(Has(xml, "<NetworkInterface address=\"" + interface_address + "\"/>"));
  EXPECT_TRUE(Has(xml, "<Peers><Peer address=\"10.231.0.1\"/><Peer address=\"10.231.0.2\"/>"
                       "<Peer address=\"10.231.0.3\"/></Peers>"));
  EXPECT_TRUE(Has(xml, "<AllowMulticast>false</AllowMulticast>"));
  EXPECT_FALSE(Has(xml, "127.0.0.1"));
  // Between hosts the messages stay below a 1500-byte MTU (Cyclone's defaults).
  EXPECT_FALSE(Has(xml, "MaxMessageSize"));
  EXPECT_FALSE(Has(xml, "FragmentSize"));
  EXPECT_THROW(MakeCycloneConfig({.participants = 6, .peers = {}}), std::invalid_argument);
  EXPECT_THROW(MakeCycloneConfig({.participants = 6, .interface_address = ""}),
               std::invalid_argument);
}

TEST(CycloneConfig, LargeRunsGetTheSwarmTuningAndACappedIndex) {
  const std::string xml = MakeCycloneConfig({.participants = 66, .index_margin = 8});
  EXPECT_TRUE(Has(xml, "<MaxAutoParticipantIndex>74</MaxAutoParticipantIndex>"));
  EXPECT_TRUE(Has(xml, "<SPDPInterval>5s</SPDPInterval>"));
  EXPECT_TRUE(Has(xml, "<HeartbeatInterval>2s</HeartbeatInterval>"));
  EXPECT_TRUE(Has(xml, "<DeliveryQueueMaxSamples>4096</DeliveryQueueMaxSamples>"));
  const std::string full = MakeCycloneConfig({.participants = 119, .index_margin = 8});
  EXPECT_TRUE(Has(full, "<MaxAutoParticipantIndex>118</MaxAutoParticipantIndex>"));
  EXPECT_THROW(MakeCycloneConfig({.participants = 120}), std::invalid_argument);
  EXPECT_THROW(MakeCycloneConfig({.participants = 0}), std::invalid_argument);
}

// Every run: a writer may keep 4 MiB unacknowledged (the 30 kB start of Cyclone's mark held a
// 256-robot world_state until the next heartbeat) and the socket buffer takes bursts.
TEST(CycloneConfig, EveryRunRaisesTheWriterMarkAndTheReceiveBuffer) {
  for (int participants : {6, 66}) {
    const std::string xml = MakeCycloneConfig({.participants = participants});
    EXPECT_TRUE(Has(xml, "<WhcHigh>4194304B</WhcHigh><WhcHighInit>4194304B</WhcHighInit>"))
        << participants;
    EXPECT_TRUE(Has(xml, "<SocketReceiveBufferSize max=\"4MiB\"/>")) << participants;
  }
}

// The agent processes' configuration: the run's, then WriteBatch on (Cyclone merges the parts
// in order); alone when no CYCLONEDDS_URI was given.
TEST(CycloneConfig, BatchedWritesAppendWriteBatchToTheRunsConfig) {
  const std::string base = MakeCycloneConfig({.participants = 6});
  const std::string batched = WithBatchedWrites(base);
  EXPECT_EQ(batched.rfind(base + ",", 0), 0u);
  EXPECT_TRUE(Has(batched.substr(base.size()), "<WriteBatch>true</WriteBatch>"));
  EXPECT_FALSE(Has(base, "WriteBatch"));
  EXPECT_EQ(WithBatchedWrites("").find(','), std::string::npos);
}

TEST(CycloneConfig, CycloneAcceptsTheGeneratedXml) {
  // A domain created from the text must come up (Cyclone rejects unknown or malformed elements).
  const DomainClaim claim(-1, 200);
  for (int participants : {4, 66}) {
    for (int loss : {0, 10}) {
      const std::string xml =
          MakeCycloneConfig({.participants = participants, .loss_per_mille = loss});
      const Participant p(claim.DomainId(), xml);
      EXPECT_GT(p.get(), 0);
    }
  }
  // The agent processes' batched variant too (one domain at a time: the first is gone).
  const Participant batched(claim.DomainId(),
                            WithBatchedWrites(MakeCycloneConfig({.participants = 4})));
  EXPECT_GT(batched.get(), 0);
}

TEST(CycloneConfig, LossInjectionIsOneInternalTestElement) {
  EXPECT_FALSE(Has(MakeCycloneConfig({.participants = 6}), "XmitLossiness"));
  const std::string small = MakeCycloneConfig({.participants = 6, .loss_per_mille = 50});
  EXPECT_TRUE(Has(small, "<Test><XmitLossiness>50</XmitLossiness></Test></Internal>"));
  // Fast repair of lost packets.
  EXPECT_TRUE(Has(small, "max=\"20ms\">10ms</HeartbeatInterval>"));
  EXPECT_TRUE(Has(small, "<NackDelay>10ms</NackDelay>"));
  const std::string large = MakeCycloneConfig({.participants = 66, .loss_per_mille = 10});
  EXPECT_TRUE(Has(large, "<Test><XmitLossiness>10</XmitLossiness></Test></Internal>"));
  EXPECT_EQ(large.find("<Internal>"), large.rfind("<Internal>"));  // one element, not two
  EXPECT_THROW(MakeCycloneConfig({.participants = 6, .loss_per_mille = 1001}),
               std::invalid_argument);
}

}  // namespace
}  // namespace swarm::wire
