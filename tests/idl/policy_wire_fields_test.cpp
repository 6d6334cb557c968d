// The `swarm/policy` wire format is driven by the QPolicySnapshot declaration: every declared
// field crosses the wire (a field without a wire member fails here, naming it), the members hold
// the layout idl/swarm.idl documents (so the bytes on the wire are those of the hand-written
// converter this replaced), and the value checks are the checkpoint reader's.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/learning/q_policy_snapshot_fields.hpp"
#include "idl/learning_convert.hpp"
#include "learner/checkpoint_codec.hpp"
#include "tests/idl/trained_policy.hpp"

namespace swarm::wire {
namespace {

using runfiles::DropReason;

core::learning::QPolicySnapshot TrainedModel() {
  core::learning::QPolicySnapshot s = testing::TrainedModel();
  s.version = 7;  // every field away from its default
  return s;
}

using testing::ModelShape;

TEST(PolicyWireFieldsTest, EveryDeclaredFieldCrossesTheWire) {
  // The checkpoint encoding visits every declared field: equal encodings = every field arrived.
  // A field declared in q_policy_snapshot_fields.hpp that idl/policy_wire_fields.hpp does not
  // carry makes Fill throw std::logic_error naming it, and this test fails.
  const core::learning::QPolicySnapshot s = TrainedModel();
  PolicyMessage message;
  ASSERT_NO_THROW(message.Fill(s, 0, 1));
  const Checked<core::learning::QPolicySnapshot> back = FromWire(message.msg(), ModelShape());
  ASSERT_TRUE(back.ok()) << back.rejection().detail;
  EXPECT_EQ(learner::EncodeFields(back.value()), learner::EncodeFields(s));
}

// The snapshot's declaration with one more field, as a change to q_policy_snapshot_fields.hpp
// would add it, for a wire that does not carry it.
struct ExtendedSnapshot {
  core::learning::QPolicySnapshot snapshot;
  double gate_threshold{0.5};
};

template <core::math::StateOf<ExtendedSnapshot> S, typename V>
void VisitFields(S& e, V& v) {
  VisitFields(e.snapshot, v);
  v.Field(e.gate_threshold, core::math::StateField{"gate_threshold"});
}

TEST(PolicyWireFieldsTest, AFieldTheWireDoesNotCarryIsNamed) {
  // (A field of a type no Carrier overload takes, say a float, does not compile instead.)
  ExtendedSnapshot e{TrainedModel()};
  swarm_wire_Policy msg{};
  PolicyWireBuffers buffers;
  WireWriter<swarm_wire_Policy> writer(msg, buffers);
  try {
    VisitFields(e, writer);
    FAIL() << "the writer sent a field the wire has no member for";
  } catch (const std::logic_error& error) {
    EXPECT_NE(std::string(error.what())
                  .find("QPolicySnapshot field 'gate_threshold' has no "
                        "swarm_wire_Policy member"),
              std::string::npos)
        << error.what();
  }
  WireProblems problems;
  ExtendedSnapshot read;
  WireReader<const swarm_wire_Policy> reader(msg, ModelShape(), problems);
  EXPECT_THROW(VisitFields(read, reader), std::logic_error);
}

TEST(PolicyWireFieldsTest, MembersHoldTheDocumentedLayout) {
  // idl/swarm.idl's Policy, member by member; the factor packed row by row (i, 0..i). Cyclone's
  // encoding is a function of these values, so equal members are equal bytes on the wire.
  const core::learning::QPolicySnapshot s = TrainedModel();
  PolicyMessage message;
  message.Fill(s, 0, 42);
  const swarm_wire_Policy& m = message.msg();
  EXPECT_EQ(m.model_id, 0u);
  EXPECT_EQ(m.run_id, 42u);
  EXPECT_EQ(m.version, 7u);
  EXPECT_EQ(m.transitions, s.transitions);
  EXPECT_EQ(m.num_actions, 2);
  EXPECT_EQ(m.atoms, 11);
  EXPECT_EQ(m.v_min, -1.0);
  EXPECT_EQ(m.v_max, 1.0);
  EXPECT_EQ(m.discount, s.discount);
  EXPECT_EQ(m.prior_lambda, s.prior.lambda_prior);
  EXPECT_EQ(m.prior_a0, s.prior.a0);
  EXPECT_EQ(m.prior_b0, s.prior.b0);
  EXPECT_EQ(std::vector<int>(m.layer_sizes._buffer, m.layer_sizes._buffer + m.layer_sizes._length),
            s.network.layer_sizes);
  EXPECT_EQ(std::vector<float>(m.weights._buffer, m.weights._buffer + m.weights._length),
            s.network.values);
  ASSERT_EQ(m.posteriors._length, 2u);
  for (std::uint32_t a = 0; a < 2; ++a) {
    const swarm_wire_ActionPosterior& w = m.posteriors._buffer[a];
    const core::math::BayesLinRegState& p = s.posteriors[a];
    ASSERT_EQ(w.precision_cholesky._length, 5u * 6u / 2u);
    std::uint32_t k = 0;
    for (int i = 0; i < 5; ++i) {
      for (int j = 0; j <= i; ++j)
        EXPECT_EQ(w.precision_cholesky._buffer[k++], p.precision_cholesky(i, j));
    }
    ASSERT_EQ(w.phi_y._length, 5u);
    for (int i = 0; i < 5; ++i) EXPECT_EQ(w.phi_y._buffer[i], p.phi_y(i));
    EXPECT_EQ(w.yy, p.yy);
    EXPECT_EQ(w.count, p.count);
  }
}

TEST(PolicyWireFieldsTest, RefillReplacesTheWholeMessage) {
  // A message refilled with a smaller model holds only the new one (no stale posteriors).
  core::learning::QPolicySnapshot dqn = TrainedModel();
  dqn.posteriors.clear();
  PolicyMessage message;
  message.Fill(TrainedModel(), 0, 1);
  message.Fill(dqn, 0, 1);
  EXPECT_EQ(message.msg().posteriors._length, 0u);
  RunShape shape = ModelShape();
  shape.bayesian = false;
  const Checked<core::learning::QPolicySnapshot> back = FromWire(message.msg(), shape);
  ASSERT_TRUE(back.ok()) << back.rejection().detail;
  EXPECT_EQ(learner::EncodeFields(back.value()), learner::EncodeFields(dqn));
}

TEST(PolicyWireFieldsTest, TheFirstReasonInTheEdgesOrderIsCounted) {
  // Field order finds the prior (declared before the posteriors) first; the edge's order
  // (idl/run_shape.hpp) counts the non-finite factor, and a shape problem before both.
  core::learning::QPolicySnapshot s = TrainedModel();
  s.prior.b0 = -1.0;
  s.posteriors[1].precision_cholesky(1, 0) = std::numeric_limits<double>::infinity();
  PolicyMessage message;
  message.Fill(s, 0, 1);
  Checked<core::learning::QPolicySnapshot> back = FromWire(message.msg(), ModelShape());
  ASSERT_FALSE(back.ok());
  EXPECT_EQ(back.rejection().reason, DropReason::kNonFinite) << back.rejection().detail;
  EXPECT_EQ(back.rejection().detail,
            "posteriors[1].precision_cholesky must be a Cholesky factor (square, finite, "
            "diagonal > 0)");
  RunShape other = ModelShape();
  other.atoms = 51;
  back = FromWire(message.msg(), other);
  ASSERT_FALSE(back.ok());
  EXPECT_EQ(back.rejection().reason, DropReason::kShape) << back.rejection().detail;
}

TEST(PolicyWireFieldsTest, TheCheckpointReaderAppliesTheSameValueChecks) {
  // One declaration of "prior > 0": the wire drops the sample as `prior`, the checkpoint reader
  // refuses the same model with the same requirement, naming the field.
  core::learning::QPolicySnapshot s = TrainedModel();
  s.prior.a0 = 0.0;
  PolicyMessage message;
  message.Fill(s, 0, 1);
  const Checked<core::learning::QPolicySnapshot> back = FromWire(message.msg(), ModelShape());
  ASSERT_FALSE(back.ok());
  EXPECT_EQ(back.rejection().reason, DropReason::kPrior);
  EXPECT_EQ(back.rejection().detail, "prior.a0 must be finite and > 0");
  const std::string bytes = learner::EncodeFields(s);
  learner::ByteReader reader(bytes, "model.bin");
  core::learning::QPolicySnapshot read;
  try {
    VisitFields(read, reader);
    FAIL() << "the checkpoint reader took a prior a0 of 0";
  } catch (const learner::CheckpointError& e) {
    EXPECT_EQ(std::string(e.what()), "model.bin: prior.a0: must be finite and > 0");
  }
}

}  // namespace
}  // namespace swarm::wire
