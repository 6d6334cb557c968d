#include "core/envs/lunar_lander.hpp"

#include <box2d/box2d.h>

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "core/envs/state_vector.hpp"
#include "core/math/sampling.hpp"

namespace swarm::core::envs {
namespace {

// Gymnasium's constants (lunar_lander.py), in its units: pixels / kScale = world units.
constexpr double kFps = 50.0;
constexpr double kScale = 30.0;
constexpr double kMainEnginePower = 13.0;
constexpr double kSideEnginePower = 0.6;
constexpr double kInitialRandom = 1000.0;
constexpr double kLegAway = 20.0;
constexpr double kLegDown = 18.0;
constexpr double kLegW = 2.0;
constexpr double kLegH = 8.0;
constexpr double kLegSpringTorque = 40.0;
constexpr double kSideEngineHeight = 14.0;
constexpr double kSideEngineAway = 12.0;
constexpr double kW = 600.0 / kScale;
constexpr double kH = 400.0 / kScale;
constexpr double kHelipadY = kH / 4;
constexpr int kChunks = LunarLander::kTerrainChunks;
constexpr int kVelocityIterations = 6 * 30;
constexpr int kPositionIterations = 2 * 30;
constexpr double kMaxNoiseSeed = 9007199254740992.0;  // 2^53

// Pose and velocity of one body, as the state vector lists them.
struct BodyState {
  double x{0.0};
  double y{0.0};
  double angle{0.0};
  double vx{0.0};
  double vy{0.0};
  double omega{0.0};
};

// Everything SetStateVector rebuilds a world from.
struct FullState {
  std::array<double, kChunks> terrain{};
  BodyState lander;
  std::array<BodyState, 2> legs;
  std::array<bool, 2> leg_contact{};
  bool game_over{false};
  double prev_shaping{0.0};
  std::uint64_t noise_seed{0};
  std::uint64_t noise_index{0};
  bool awake{true};
};

b2Vec2 Vec(double x, double y) { return {static_cast<float>(x), static_cast<float>(y)}; }

BodyState Read(const b2Body& b) {
  return {b.GetPosition().x,       b.GetPosition().y,       b.GetAngle(),
          b.GetLinearVelocity().x, b.GetLinearVelocity().y, b.GetAngularVelocity()};
}

b2BodyDef DynamicDef(const BodyState& s) {
  b2BodyDef def;
  def.type = b2_dynamicBody;
  def.position = Vec(s.x, s.y);
  def.angle = static_cast<float>(s.angle);
  return def;
}

// Velocities are set once the fixtures exist: adding a fixture moves the centre of mass and
// Box2D then shifts the linear velocity by omega x (centre shift), which would change the state.
void SetMotion(const BodyState& s, bool awake, b2Body* body) {
  body->SetLinearVelocity(Vec(s.vx, s.vy));
  body->SetAngularVelocity(static_cast<float>(s.omega));
  body->SetAwake(awake);
}

// Sets game_over when anything touches the lander body, and each leg's ground contact on the
// begin and end of its contacts (Gymnasium's ContactDetector). A flag, not a count, as there: a
// leg sliding onto the next terrain edge begins that contact before the old one ends (Box2D
// puts new contacts first in its list), so the flag clears while the leg still touches.
class ContactFlags : public b2ContactListener {
 public:
  b2Body* lander{nullptr};
  std::array<b2Body*, 2> legs{};
  bool game_over{false};
  std::array<bool, 2> leg_contact{};

  void BeginContact(b2Contact* contact) override {
    if (Touches(contact, lander)) game_over = true;
    for (std::size_t i = 0; i < 2; ++i) {
      if (Touches(contact, legs[i])) leg_contact[i] = true;
    }
  }
  void EndContact(b2Contact* contact) override {
    for (std::size_t i = 0; i < 2; ++i) {
      if (Touches(contact, legs[i])) leg_contact[i] = false;
    }
  }

 private:
  static bool Touches(b2Contact* c, const b2Body* body) {
    return c->GetFixtureA()->GetBody() == body || c->GetFixtureB()->GetBody() == body;
  }
};

}  // namespace

struct LunarLander::Physics {
  // Declared before the world, so it outlives it.
  ContactFlags contacts;
  b2World world{b2Vec2(0.0f, -10.0f)};
  std::array<double, kChunks> terrain{};
  b2Body* lander{nullptr};
  std::array<b2Body*, 2> legs{};
  double prev_shaping{0.0};
  bool has_prev_shaping{true};  // false only before the first step of a Reset episode
  std::uint64_t noise_seed{0};
  std::uint64_t noise_index{0};

  // Gymnasium's reset, with the bodies at `s`'s poses and velocities.
  explicit Physics(const FullState& s) : terrain(s.terrain) {
    world.SetContactListener(&contacts);
    b2BodyDef moon_def;
    b2Body* moon = world.CreateBody(&moon_def);
    b2EdgeShape edge;
    edge.SetTwoSided(Vec(0, 0), Vec(kW, 0));
    b2FixtureDef base;
    base.shape = &edge;  // pybox2d's defaults: density 0, friction 0.2
    moon->CreateFixture(&base);
    for (int i = 0; i + 1 < kChunks; ++i) {
      b2EdgeShape chunk;
      chunk.SetTwoSided(Vec(kW / (kChunks - 1) * i, s.terrain[static_cast<std::size_t>(i)]),
                        Vec(kW / (kChunks - 1) * (i + 1),
                            s.terrain[static_cast<std::size_t>(i + 1)]));
      b2FixtureDef f;
      f.shape = &chunk;
      f.density = 0.0f;
      f.friction = 0.1f;
      moon->CreateFixture(&f);
    }

    const b2BodyDef lander_def = DynamicDef(s.lander);
    lander = world.CreateBody(&lander_def);
    constexpr std::array<std::array<double, 2>, 6> kPoly{
        {{-14, 17}, {-17, 0}, {-17, -10}, {17, -10}, {17, 0}, {14, 17}}};
    std::array<b2Vec2, 6> vertices{};
    for (std::size_t k = 0; k < kPoly.size(); ++k) {
      vertices[k] = Vec(kPoly[k][0] / kScale, kPoly[k][1] / kScale);
    }
    b2PolygonShape hull;
    hull.Set(vertices.data(), static_cast<int32>(vertices.size()));
    b2FixtureDef lander_fixture;
    lander_fixture.shape = &hull;
    lander_fixture.density = 5.0f;
    lander_fixture.friction = 0.1f;
    lander_fixture.restitution = 0.0f;
    lander_fixture.filter.categoryBits = 0x0010;
    lander_fixture.filter.maskBits = 0x0001;
    lander->CreateFixture(&lander_fixture);
    SetMotion(s.lander, s.awake, lander);

    for (std::size_t k = 0; k < 2; ++k) {
      const double i = k == 0 ? -1.0 : 1.0;
      const b2BodyDef leg_def = DynamicDef(s.legs[k]);
      legs[k] = world.CreateBody(&leg_def);
      b2PolygonShape box;
      box.SetAsBox(static_cast<float>(kLegW / kScale), static_cast<float>(kLegH / kScale));
      b2FixtureDef leg_fixture;
      leg_fixture.shape = &box;
      leg_fixture.density = 1.0f;
      leg_fixture.restitution = 0.0f;
      leg_fixture.filter.categoryBits = 0x0020;
      leg_fixture.filter.maskBits = 0x0001;
      legs[k]->CreateFixture(&leg_fixture);
      SetMotion(s.legs[k], s.awake, legs[k]);
      b2RevoluteJointDef joint;
      joint.bodyA = lander;
      joint.bodyB = legs[k];
      joint.localAnchorA = Vec(0, 0);
      joint.localAnchorB = Vec(i * kLegAway / kScale, kLegDown / kScale);
      joint.enableMotor = true;
      joint.enableLimit = true;
      joint.maxMotorTorque = static_cast<float>(kLegSpringTorque);
      joint.motorSpeed = static_cast<float>(0.3 * i);
      joint.lowerAngle = static_cast<float>(k == 0 ? 0.9 - 0.5 : -0.9);
      joint.upperAngle = static_cast<float>(k == 0 ? 0.9 : -0.9 + 0.5);
      world.CreateJoint(&joint);
    }
    contacts.lander = lander;
    contacts.legs = legs;
    contacts.game_over = s.game_over;
    contacts.leg_contact = s.leg_contact;
    prev_shaping = s.prev_shaping;
    noise_seed = s.noise_seed;
    noise_index = s.noise_index;
  }

  std::array<double, LunarLander::kObsDim> State() const {
    const b2Vec2& pos = lander->GetPosition();
    const b2Vec2& vel = lander->GetLinearVelocity();
    return {(pos.x - kW / 2) / (kW / 2),
            (pos.y - (kHelipadY + kLegDown / kScale)) / (kH / 2),
            vel.x * (kW / 2) / kFps,
            vel.y * (kH / 2) / kFps,
            lander->GetAngle(),
            20.0 * lander->GetAngularVelocity() / kFps,
            contacts.leg_contact[0] ? 1.0 : 0.0,
            contacts.leg_contact[1] ? 1.0 : 0.0};
  }

  // Applies the engine of `action` (0..3) with the dispersion of the next noise index.
  // Returns (main power, side power).
  std::array<double, 2> FireEngine(int action) {
    math::Rng noise = math::MakeRng(noise_seed, {noise_index});
    ++noise_index;
    const double d0 = math::SampleUniform(-1.0, 1.0, noise) / kScale;
    const double d1 = math::SampleUniform(-1.0, 1.0, noise) / kScale;
    const double angle = lander->GetAngle();
    const double tip_x = std::sin(angle);
    const double tip_y = std::cos(angle);
    const double side_x = -tip_y;
    const double side_y = tip_x;
    const double px = lander->GetPosition().x;
    const double py = lander->GetPosition().y;
    if (action == 2) {
      const double ox = tip_x * (4 / kScale + 2 * d0) + side_x * d1;
      const double oy = -tip_y * (4 / kScale + 2 * d0) - side_y * d1;
      lander->ApplyLinearImpulse(Vec(-ox * kMainEnginePower, -oy * kMainEnginePower),
                                 Vec(px + ox, py + oy), true);
      return {1.0, 0.0};
    }
    if (action == 1 || action == 3) {
      const double direction = action - 2;
      const double ox = tip_x * d0 + side_x * (3 * d1 + direction * kSideEngineAway / kScale);
      const double oy = -tip_y * d0 - side_y * (3 * d1 + direction * kSideEngineAway / kScale);
      // Gymnasium's point: 17 along x but kSideEngineHeight (14) along y (a known quirk).
      lander->ApplyLinearImpulse(
          Vec(-ox * kSideEnginePower, -oy * kSideEnginePower),
          Vec(px + ox - tip_x * 17 / kScale, py + oy + tip_y * kSideEngineHeight / kScale), true);
      return {0.0, 1.0};
    }
    return {0.0, 0.0};
  }
};

namespace {

double ShapingOf(const std::array<double, LunarLander::kObsDim>& s) {
  return -100 * std::sqrt(s[0] * s[0] + s[1] * s[1]) - 100 * std::sqrt(s[2] * s[2] + s[3] * s[3]) -
         100 * std::abs(s[4]) + 10 * s[6] + 10 * s[7];
}

}  // namespace

LunarLander::LunarLander() = default;
LunarLander::~LunarLander() = default;
LunarLander::LunarLander(LunarLander&&) noexcept = default;
LunarLander& LunarLander::operator=(LunarLander&&) noexcept = default;

LunarLander::LunarLander(const LunarLander& other) : steps_(other.steps_) {
  if (other.physics_) SetStateVector(other.StateVector(), other.steps_);
}

LunarLander& LunarLander::operator=(const LunarLander& other) {
  if (this != &other) {
    LunarLander copy(other);
    *this = std::move(copy);
  }
  return *this;
}

Eigen::VectorXf LunarLander::Reset(math::Rng& rng) {
  FullState s;
  std::array<double, kChunks + 1> height{};
  for (double& h : height) h = math::SampleUniform(0.0, kH / 2, rng);
  for (int i = kChunks / 2 - 2; i <= kChunks / 2 + 2; ++i) {
    height[static_cast<std::size_t>(i)] = kHelipadY;
  }
  for (int i = 0; i < kChunks; ++i) {
    // height[-1] is Python's last element; 0.33 is Gymnasium's, not 1/3.
    const double left = height[static_cast<std::size_t>(i == 0 ? kChunks : i - 1)];
    s.terrain[static_cast<std::size_t>(i)] =
        0.33 * (left + height[static_cast<std::size_t>(i)] + height[static_cast<std::size_t>(i + 1)]);
  }
  s.lander = {kW / 2, kH, 0.0, 0.0, 0.0, 0.0};
  for (std::size_t k = 0; k < 2; ++k) {
    const double i = k == 0 ? -1.0 : 1.0;
    s.legs[k] = {kW / 2 - i * kLegAway / kScale, kH, 0.05 * i, 0.0, 0.0, 0.0};
  }
  const double push_x = math::SampleUniform(-kInitialRandom, kInitialRandom, rng);
  const double push_y = math::SampleUniform(-kInitialRandom, kInitialRandom, rng);
  s.noise_seed = rng() >> 11;
  physics_ = std::make_unique<Physics>(s);
  physics_->has_prev_shaping = false;
  physics_->lander->ApplyForceToCenter(Vec(push_x, push_y), true);
  // Gymnasium's reset ends with one no-op step; its reward is discarded, its shaping kept.
  Step(0);
  steps_ = 0;
  return Observation();
}

EnvStep LunarLander::Step(int action) {
  if (!physics_) throw std::logic_error("LunarLander::Step: call Reset or SetStateVector first");
  if (action < 0 || action >= kNumActions) {
    throw std::invalid_argument("LunarLander: action must be in [0, 4), got " +
                                std::to_string(action));
  }
  Physics& p = *physics_;
  const std::array<double, 2> power = p.FireEngine(action);
  p.world.Step(static_cast<float>(1.0 / kFps), kVelocityIterations, kPositionIterations);
  const std::array<double, kObsDim> s = p.State();
  const double shaping = ShapingOf(s);
  // The first step of an episode (the one inside Reset) has no previous shaping: reward 0.
  EnvStep out;
  out.reward = p.has_prev_shaping ? shaping - p.prev_shaping : 0.0;
  p.prev_shaping = shaping;
  p.has_prev_shaping = true;
  out.reward -= power[0] * 0.30;
  out.reward -= power[1] * 0.03;
  if (p.contacts.game_over || std::abs(s[0]) >= 1.0) {
    out.terminated = true;
    out.reward = -100.0;
  }
  if (!p.lander->IsAwake()) {
    out.terminated = true;
    out.reward = 100.0;
  }
  ++steps_;
  out.truncated = steps_ >= kMaxSteps;
  out.observation = Observation();
  return out;
}

Eigen::VectorXd LunarLander::StateVector() const {
  if (!physics_) throw std::logic_error("LunarLander::StateVector: no world yet");
  const Physics& p = *physics_;
  Eigen::VectorXd v(kStateDim);
  int k = 0;
  for (double h : p.terrain) v(k++) = h;
  for (const b2Body* b : std::array<const b2Body*, 3>{p.lander, p.legs[0], p.legs[1]}) {
    const BodyState s = Read(*b);
    for (double x : {s.x, s.y, s.angle, s.vx, s.vy, s.omega}) v(k++) = x;
  }
  v(k++) = p.contacts.leg_contact[0] ? 1.0 : 0.0;
  v(k++) = p.contacts.leg_contact[1] ? 1.0 : 0.0;
  v(k++) = p.contacts.game_over ? 1.0 : 0.0;
  v(k++) = p.prev_shaping;
  v(k++) = static_cast<double>(p.noise_seed);
  v(k++) = static_cast<double>(p.noise_index);
  v(k++) = p.lander->IsAwake() ? 1.0 : 0.0;
  return v;
}

void LunarLander::SetStateVector(const Eigen::Ref<const Eigen::VectorXd>& v, int steps) {
  CheckStateSize(v, kStateDim, "LunarLander");
  if (steps < 0) throw std::invalid_argument("LunarLander::SetStateVector: steps must be >= 0");
  for (int i = 0; i < kStateDim; ++i) {
    if (!std::isfinite(v(i))) {
      throw std::invalid_argument("LunarLander: state field " + std::string(kStateFields[i]) +
                                  " is not finite");
    }
  }
  const auto flag = [&](int i) {
    if (v(i) != 0.0 && v(i) != 1.0) {
      throw std::invalid_argument("LunarLander: state field " + std::string(kStateFields[i]) +
                                  " must be 0 or 1");
    }
    return v(i) == 1.0;
  };
  const auto count = [&](int i, double limit) {
    if (v(i) < 0.0 || v(i) >= limit || v(i) != std::floor(v(i))) {
      throw std::invalid_argument("LunarLander: state field " + std::string(kStateFields[i]) +
                                  " must be an integer in [0, 2^53)");
    }
    return static_cast<std::uint64_t>(v(i));
  };
  FullState s;
  int k = 0;
  for (double& h : s.terrain) h = v(k++);
  for (BodyState* b : {&s.lander, &s.legs[0], &s.legs[1]}) {
    *b = {v(k), v(k + 1), v(k + 2), v(k + 3), v(k + 4), v(k + 5)};
    k += 6;
  }
  s.leg_contact = {flag(k), flag(k + 1)};
  s.game_over = flag(k + 2);
  s.prev_shaping = v(k + 3);
  s.noise_seed = count(k + 4, kMaxNoiseSeed);
  s.noise_index = count(k + 5, kMaxNoiseSeed);
  s.awake = flag(k + 6);
  physics_ = std::make_unique<Physics>(s);
  steps_ = steps;
}

Eigen::VectorXf LunarLander::Observation() const {
  if (!physics_) throw std::logic_error("LunarLander::Observation: no world yet");
  const std::array<double, kObsDim> s = physics_->State();
  Eigen::VectorXf obs(kObsDim);
  for (int i = 0; i < kObsDim; ++i) obs(i) = static_cast<float>(s[static_cast<std::size_t>(i)]);
  return obs;
}

double LunarLander::Shaping() const {
  if (!physics_) throw std::logic_error("LunarLander::Shaping: no world yet");
  return ShapingOf(physics_->State());
}

}  // namespace swarm::core::envs
