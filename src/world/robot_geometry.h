// src/world/robot_geometry.h (internal): the Khepera's fixed geometry, in the robot frame
// (x forward, y left, z up, origin on the floor under the body centre). These are the robot's
// build, not tuning knobs; masses, motors and sensors are parameters (world_param_table).
//
// Arm: a hinge at kPivot about -y. Arm angle q (rad) = 0 with the gripper lowered to the floor in
// front (raw 255), rising as raw falls: q = (1 - raw/255) * kArmSpanQ, so raw 128 ~ straight up and
// raw 0 = lowered behind the robot ("0 bottom back .. 255 bottom forward"). The bodies are built at
// q = kArmBuildQ (straight up), where ODE's hinge angle is 0, so the hinge stays inside [-pi, pi].
// Lowered, the fingers hang just in front of the body (x 32..44 mm): a peg touching the body front
// (centre at 35 mm for 1.5 cm, 42.5 mm for 3 cm) is between them, so "bring the object to the front,
// lower the arm, close" works without backing up.
// Fingers: two sliders on the arm, travel 0 (open, inner faces 21 mm from the centre line: 42 mm
// opening for objects up to 40 mm) .. kFingerTravel (closed, 1 mm); raw = 255 * travel / kFingerTravel.
#pragma once

namespace categorize::world::geometry {

inline constexpr double kBodyRadius = 0.0275;    // m, 55 mm Khepera
inline constexpr double kChassisBottom = 0.003;  // m, ground clearance
inline constexpr double kChassisHeight = 0.030;  // m, top at 33 mm (32 mm body + turret plate)
inline constexpr double kCasterRadius = 0.003;   // m
inline constexpr double kCasterX = 0.022;        // m, casters at +-22 mm (PITFALLS: against tipping)
inline constexpr double kCasterLift = 0.0005;    // m, casters a hair above the floor: wheels carry the load
inline constexpr double kAmbientHeight = 0.015;  // m, ambient / IR sensor row

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kPivot[3] = {0.020, 0, 0.040};  // arm hinge
inline constexpr double kArmSpanQ = 1.5 * kPi;          // rad, raw 255 -> 0
inline constexpr double kArmBuildQ = 0.75 * kPi;        // rad, straight up
inline constexpr double kArmCom[3] = {0.030, 0, 0.026};  // arm body centre (lowered pose)
inline constexpr double kLinkLength = 0.018, kLinkWidth = 0.010, kLinkThickness = 0.004;  // m, pivot -> hand
inline constexpr double kHandSize[3] = {0.012, 0.048, 0.003};      // m, crossbar carrying the fingers
inline constexpr double kHandCentre[3] = {0.038, 0, 0.0245};       // m (lowered pose), above 2 cm objects
inline constexpr double kGripCentre[3] = {0.038, 0, 0.013};        // m, between the fingers (lowered)
inline constexpr double kFingerSize[3] = {0.012, 0.003, 0.020};    // m, depth (x 32..44 mm), thickness, height
inline constexpr double kFingerOpen = 0.021;                       // m, inner face offset when open
inline constexpr double kFingerCentreZ = 0.013;                    // m (lowered pose): spans 3..23 mm
inline constexpr double kFingerTravel = 0.020;                     // m, open -> closed per finger
inline constexpr double kReach = 0.065;                            // m, body + lowered gripper from centre

}  // namespace categorize::world::geometry
