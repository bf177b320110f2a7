// src/models/smm/processes.cpp: the EBA processes and the [S] Eq. 4 association rule.
#include "models/smm/processes.h"

#include <algorithm>
#include <cmath>

namespace categorize::smm {

double logistic(double x) { return 1.0 / (1.0 + std::exp(-x)); }

double ramp(double x, double centre, double half_width) {
  const double t = std::clamp((x - (centre - half_width)) / (2.0 * half_width), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

Wheels move_forward(const SmmParams& p) { return {p.forward_speed, p.forward_speed}; }

Wheels avoid_obstacle(const SmmParams& p, const Proximity& x) {
  // weighted proximity on each side; the front pair (2, 3) weighs 1
  const double left = p.avoid_lateral_weight * x[0] + p.avoid_diagonal_weight * x[1] + x[2];
  const double right = p.avoid_lateral_weight * x[5] + p.avoid_diagonal_weight * x[4] + x[3];
  const double front = std::max(x[2], x[3]);
  // obstacle on the right (right > left): turn left, away from it (right wheel up, left down).
  // DEVIATION [S] 2.2: the text says "left speed up, right speed down", which for a differential
  // drive moving forward is a right turn, into the obstacle; we implement the avoidance it names.
  double turn = p.avoid_gain * (right - left);
  // head on: turn anyway, to the side with less proximity (soft tie-break, default to the left)
  turn += p.avoid_head_on_gain * front * std::tanh((right - left) / p.avoid_tie_width + p.avoid_tie_bias);
  Wheels o = turn_left(turn);
  o.left -= p.avoid_brake * front;
  o.right -= p.avoid_brake * front;
  return o;
}

void update_contact(const SmmParams& p, const Proximity& x, double& contact_left, double& contact_right) {
  // a side is "on" when its lateral or its diagonal sensor is on (a small peg slips between the
  // beams of one sensor); the setpoint below is held on the lateral sensor
  const double on_left = ramp(std::max(x[0], x[1]), p.turn_on_threshold, p.turn_on_width);
  const double on_right = ramp(std::max(x[5], x[4]), p.turn_on_threshold, p.turn_on_width);
  contact_left = std::max(on_left, p.turn_memory * contact_left);
  contact_right = std::max(on_right, p.turn_memory * contact_right);
}

Wheels turn_towards_object(const SmmParams& p, const Proximity& x, double contact_left, double contact_right) {
  // too far from the setpoint -> turn towards the side; too close -> away (P control)
  // the held reading: the lateral sensor, or the diagonal one if it sees more (a peg that slipped
  // forward, between the two cones, must push the robot away, not further in)
  const double held_left = std::max(x[0], p.turn_diagonal_weight * x[1]);
  const double held_right = std::max(x[5], p.turn_diagonal_weight * x[4]);
  double err_left = p.turn_setpoint - held_left;
  double err_right = p.turn_setpoint - held_right;
  // DEVIATION [S] 2.3 (model.turn_in_front_inhibition): turning IN towards a contact is the steering
  // of moving along; it fades while that side's front sensor sees the object (it is already ahead and
  // avoid obstacle turns away from it), else the two balance and the robot parks facing the peg.
  // Turning away (too close) is untouched. Paper silent; docs/model-smm.md "Moving along"
  if (err_left > 0) err_left *= std::max(0.0, 1.0 - p.turn_in_front_inhibition * x[2]);
  if (err_right > 0) err_right *= std::max(0.0, 1.0 - p.turn_in_front_inhibition * x[3]);
  const double towards_left = p.turn_gain * contact_left * err_left;
  const double towards_right = p.turn_gain * contact_right * err_right;
  Wheels o = turn_left(towards_left - towards_right);
  // moving along something: slower, so the contact is kept through the turn
  const double slow = p.turn_slowdown * std::max(contact_left, contact_right);
  o.left -= slow;
  o.right -= slow;
  return o;
}

Wheels leave_object(const SmmParams& p, double avoid_drive, double contact_left, double contact_right) {
  // away from the side of the contact: contact on the left -> turn right
  Wheels o = turn_left(-p.leave_turn_gain * avoid_drive * (contact_left - contact_right));
  o.left += p.leave_forward_gain * avoid_drive;
  o.right += p.leave_forward_gain * avoid_drive;
  return o;
}

Wheels bring_to_nest(const SmmParams& p, const Light& light, double activity) {
  // light vector in the robot frame; turn in proportion to its bearing, weighted by its contrast
  double lx = 0, ly = 0, total = 0;
  for (int i = 0; i < robot::kAmbientCount; ++i) {
    lx += light[i] * std::cos(kSensorBearing[i]);
    ly += light[i] * std::sin(kSensorBearing[i]);
    total += light[i];
  }
  if (total <= 1e-9) return {};
  const double contrast = std::min(1.0, std::hypot(lx, ly) / total);
  const double bearing = std::atan2(ly, lx);  // (-pi, pi], + = left
  return turn_left(p.nest_gain * activity * contrast * bearing / 3.141592653589793);
}

double front_balance(const Proximity& x, double& front) {
  front = x[2] + x[3];
  return front > 1e-9 ? (x[2] - x[3]) / front : 0.0;
}

double object_bearing(const Proximity& x, double& strength) {
  double sum = 0, weighted = 0;
  for (int i = 0; i < 6; ++i) {
    sum += x[i];
    weighted += x[i] * kSensorBearing[i];
  }
  strength = sum;
  return sum > 1e-9 ? weighted / sum : 0.0;
}

void association_update(float v, float q, const Eigen::Ref<const Eigen::VectorXf>& a, Eigen::VectorXf& w, float eta,
                        float epsilon) {
  if (v == 0.0f) return;
  for (Eigen::Index j = 0; j < w.size(); ++j) w[j] += v * (eta * q * a[j] - epsilon * (q + a[j]) * w[j]);  // [S] Eq. 4
}

}  // namespace categorize::smm
