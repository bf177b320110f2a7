// src/models/smm/processes.h: the processes of the Extended Braitenberg Architecture ([S] 2.2)
// as pure functions of sensor values and internal quantities. Each returns its output onto the
// two speed quantities; the model adds them ([S] Eq. 1: s = sum_i o_i). Also the association
// rule of [S] Eq. 4.
//
// Sensor convention (robot/interface.h): IR 0..5 front left to right, 6 back right, 7 back left;
// x_i = ir_i / 1023 in [0, 1]. A positive turn is to the left (left wheel slower).
#pragma once
#include "models/smm/smm_params.h"
#include "robot/interface.h"

#include <Eigen/Core>
#include <array>

namespace categorize::smm {

using Proximity = std::array<double, robot::kIrCount>;   // x_i = ir_i / 1023
using Light = std::array<double, robot::kAmbientCount>;  // ambient_i / 1023

struct Wheels {
  double left = 0;   // m/s
  double right = 0;  // m/s
  Wheels& operator+=(const Wheels& o) {
    left += o.left;
    right += o.right;
    return *this;
  }
};
inline Wheels turn_left(double amount) { return {-amount, amount}; }  // + = turn left, - = right

// bearing of the sensors 0..7 in rad, + = left of the heading
constexpr std::array<double, 8> kSensorBearing = {1.5708, 0.7854, 0.1745, -0.1745, -0.7854, -1.5708, -2.7925, 2.7925};

double logistic(double x);
// soft threshold with exact zeros: 0 below centre - half_width, 1 above centre + half_width,
// smoothstep between
double ramp(double x, double centre, double half_width);

// move forward: the default speed on both wheels.
Wheels move_forward(const SmmParams& p);

// avoid obstacle (reflex part): grows with proximity; an obstacle on the right speeds the left
// wheel up and slows the right one (turn left), and vice versa; frontal proximity brakes.
Wheels avoid_obstacle(const SmmParams& p, const Proximity& x);

// Contact trace of turn towards object: c <- max(on(x_lateral), memory * c), on() a ramp.
void update_contact(const SmmParams& p, const Proximity& x, double& contact_left, double& contact_right);

// turn towards object: holds a lateral sensor that is (or just was) on at turn_setpoint.
Wheels turn_towards_object(const SmmParams& p, const Proximity& x, double contact_left, double contact_right);

// learned part of avoid obstacle: the avoid drive L turns away from the side of the contact.
Wheels leave_object(const SmmParams& p, double avoid_drive, double contact_left, double contact_right);

// bring to nest: phototaxis on the ambient sensors, scaled by the process's activity in [0, 1].
Wheels bring_to_nest(const SmmParams& p, const Light& light, double activity);

// IR-weighted bearing of whatever the front sensors see (rad, + = left); `strength` = sum of x_0..5.
double object_bearing(const Proximity& x, double& strength);

// (x_2 - x_3) / (x_2 + x_3): + = the object ahead is left of the centre line; `front` = x_2 + x_3.
double front_balance(const Proximity& x, double& front);

// [S] Eq. 4: dw_j = v (eta Q a_j - epsilon (Q + a_j) w_j), for all j.
void association_update(float v, float q, const Eigen::Ref<const Eigen::VectorXf>& a, Eigen::VectorXf& w, float eta,
                        float epsilon);

}  // namespace categorize::smm
