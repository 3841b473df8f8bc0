#include "quad/monitor/sample_assembler.h"

namespace quad {
namespace {
constexpr unsigned kTruth = SampleAssembler::kTruth, kEstimate = SampleAssembler::kEstimate,
                   kSetpoint = SampleAssembler::kSetpoint, kActuator = SampleAssembler::kActuator,
                   kAll = 15;
}

SampleAssembler::Parts& SampleAssembler::at(long step) {
  Parts& p = parts_[step];
  p.s.step = step;
  if (step > newest_) newest_ = step;
  return p;
}

void SampleAssembler::mark(long step, Parts& p, unsigned part) {
  p.have |= part;
  if (p.have == kAll && step > newest_complete_) newest_complete_ = step;
}

void SampleAssembler::add_truth(long step, double t, const RigidBodyState& x,
                                const PlantTruth& plant) {
  if (step < next_) return;
  Parts& p = at(step);
  p.s.t = t;
  p.s.truth = x;
  p.s.plant = plant;
  mark(step, p, kTruth);
}

void SampleAssembler::add_estimate(long step, const ObserverOutput& e) {
  if (step < next_) return;
  Parts& p = at(step);
  p.s.estimate = e;
  mark(step, p, kEstimate);
}

void SampleAssembler::add_setpoint(long step, const PositionOutput& sp,
                                   const TrajectorySample& ref) {
  if (step < next_) return;
  Parts& p = at(step);
  p.s.setpoint = sp;
  p.s.reference = ref;
  mark(step, p, kSetpoint);
}

void SampleAssembler::add_actuator(long step, const AttitudeOutput& a) {
  if (step < next_) return;
  Parts& p = at(step);
  if (p.have & kActuator) return;  // the first command of a step (a standby's comes too)
  p.s.actuator = a;
  mark(step, p, kActuator);
}

std::string SampleAssembler::waiting_for() const {
  if (parts_.empty()) return "no step pending";
  const auto& [step, p] = *parts_.begin();
  std::string lacks;
  const char* names[] = {"truth", "estimate", "setpoint", "actuator"};
  for (unsigned i = 0; i < 4; ++i)
    if (!(p.have & (1u << i))) lacks += (lacks.empty() ? "" : ", ") + std::string(names[i]);
  return "step " + std::to_string(step) + " lacks " + lacks;
}

unsigned SampleAssembler::stalling_parts() const {
  if (parts_.size() < 2) return 0;
  return kAll & ~parts_.begin()->second.have;
}

std::vector<VehicleSample> SampleAssembler::pop_complete() {
  std::vector<VehicleSample> out;
  while (!parts_.empty()) {
    auto first = parts_.begin();
    if (first->second.have == kAll) {
      out.push_back(first->second.s);
      handed_out_ = true;
      next_ = first->first + 1;
      parts_.erase(first);
      continue;
    }
    if (window_ <= 0) {
      // Lock-step: every step, in order, once the first one is out. Before it, a monitor that
      // joined late starts where its feeds' histories overlap: the steps older than the first
      // complete one lack a part that left some writer's history already, and never come.
      if (handed_out_) break;
      if (newest_complete_ <= first->first) break;  // no later step is complete
      ++skipped_at_start_;
      next_ = first->first + 1;
      parts_.erase(first);
      continue;
    }
    // Real time: give the oldest up once a step `window` newer is complete (every complete
    // step at or after the oldest pending one is still pending: they go out in order), or
    // once a part came for a step `max_pending` newer.
    if (newest_complete_ < first->first + window_ && newest_ < first->first + max_pending_) break;
    ++dropped_;
    next_ = first->first + 1;
    parts_.erase(first);
  }
  return out;
}

std::vector<VehicleSample> SampleAssembler::pop_remaining() {
  std::vector<VehicleSample> out = pop_complete();
  for (const auto& [step, p] : parts_) {
    if (p.have == kAll) {
      out.push_back(p.s);
      handed_out_ = true;
    } else {
      ++dropped_;
    }
    next_ = step + 1;
  }
  parts_.clear();
  return out;
}

}  // namespace quad
