#include "core/envs/half_cheetah.hpp"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <stdexcept>
#include <string>

#include "core/envs/half_cheetah_model.hpp"
#include "core/envs/state_vector.hpp"
#include "core/math/sampling.hpp"

namespace swarm::core::envs {
namespace {

mjData* CopyOf(const mjModel* model, const mjData* source) {
  mjData* data = mj_makeData(model);
  mj_copyData(data, model, source);
  return data;
}

}  // namespace

void HalfCheetah::DataDeleter::operator()(mjData* d) const { mj_deleteData(d); }

HalfCheetah::HalfCheetah() : model_(CompileHalfCheetahModel()), data_(mj_makeData(model_.get())) {
  mj_forward(model_.get(), data_.get());
}

HalfCheetah::HalfCheetah(const HalfCheetah& other)
    : model_(other.model_), data_(CopyOf(model_.get(), other.data_.get())), steps_(other.steps_) {}

HalfCheetah& HalfCheetah::operator=(const HalfCheetah& other) {
  if (this != &other) {
    model_ = other.model_;
    data_.reset(CopyOf(model_.get(), other.data_.get()));
    steps_ = other.steps_;
  }
  return *this;
}

HalfCheetah::HalfCheetah(HalfCheetah&& other) noexcept = default;
HalfCheetah& HalfCheetah::operator=(HalfCheetah&& other) noexcept = default;
HalfCheetah::~HalfCheetah() = default;

double HalfCheetah::Dt() const { return model_->opt.timestep * kFrameSkip; }

Eigen::VectorXf HalfCheetah::Reset(math::Rng& rng) {
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  mj_resetData(m, d);
  for (int i = 0; i < kNq; ++i) {
    d->qpos[i] = m->qpos0[i] + math::SampleUniform(-kResetNoiseScale, kResetNoiseScale, rng);
  }
  Eigen::Map<Eigen::VectorXd> qvel(d->qvel, kNq);
  math::FillStandardNormal(rng, qvel);
  qvel *= kResetNoiseScale;
  mj_forward(m, d);
  steps_ = 0;
  return Observation();
}

EnvStep HalfCheetah::Step(const Eigen::Ref<const Eigen::VectorXd>& action) {
  if (action.size() != kActionDim || !action.allFinite()) {
    throw std::invalid_argument("HalfCheetah: the action must be " + std::to_string(kActionDim) +
                                " finite numbers, got " + std::to_string(action.size()) +
                                (action.allFinite() ? "" : " with a non-finite one"));
  }
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  std::copy(action.data(), action.data() + kActionDim, d->ctrl);
  const double x_before = d->qpos[0];
  for (int k = 0; k < kFrameSkip; ++k) mj_step(m, d);
  const double x_velocity = (d->qpos[0] - x_before) / Dt();
  EnvStep out;
  out.reward = kForwardRewardWeight * x_velocity - kCtrlCostWeight * action.squaredNorm();
  ++steps_;
  out.truncated = steps_ >= kMaxSteps;
  out.observation = Observation();
  return out;
}

Eigen::VectorXd HalfCheetah::StateVector() const {
  Eigen::VectorXd v(kStateDim);
  v << Eigen::Map<const Eigen::VectorXd>(data_->qpos, kNq),
      Eigen::Map<const Eigen::VectorXd>(data_->qvel, kNq),
      Eigen::Map<const Eigen::VectorXd>(data_->qacc_warmstart, kNq);
  return v;
}

void HalfCheetah::SetStateVector(const Eigen::Ref<const Eigen::VectorXd>& v, int steps) {
  CheckStateSize(v, kStateDim, "HalfCheetah");
  if (!v.allFinite()) throw std::invalid_argument("HalfCheetah: the state must be finite");
  if (steps < 0) throw std::invalid_argument("HalfCheetah::SetStateVector: steps must be >= 0");
  mjData* d = data_.get();
  Eigen::Map<Eigen::VectorXd>(d->qpos, kNq) = v.segment(0, kNq);
  Eigen::Map<Eigen::VectorXd>(d->qvel, kNq) = v.segment(kNq, kNq);
  mj_forward(model_.get(), d);
  // mj_forward leaves its own result in qacc_warmstart; the next step must start from the saved
  // one, as the recorded step did.
  Eigen::Map<Eigen::VectorXd>(d->qacc_warmstart, kNq) = v.segment(2 * kNq, kNq);
  steps_ = steps;
}

Eigen::VectorXf HalfCheetah::Observation() const {
  Eigen::VectorXf obs(kObsDim);
  obs << Eigen::Map<const Eigen::VectorXd>(data_->qpos + 1, kNq - 1).cast<float>(),
      Eigen::Map<const Eigen::VectorXd>(data_->qvel, kNq).cast<float>();
  return obs;
}

}  // namespace swarm::core::envs
