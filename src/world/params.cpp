// src/world/params.cpp: the world's parameter tables (key, default, unit, range, reason) and the
// default object sets of both papers. docs/world.md mirrors these tables.
#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "world/robot_geometry.h"
#include "world/world.h"

namespace categorize::world {

const ParamTable<ObjectKind>& object_kind_table() {
  static const ParamTable<ObjectKind> table = [] {
    ParamTable<ObjectKind> t;
    t.integer("count", &ObjectKind::count, 20, Bounds::closed(0, 200), "1",
              "objects of this kind placed at the start; both papers use 20 of each kind")
        .real("diameter", &ObjectKind::diameter, 0.015, Bounds::closed(0.005, 0.04), "m",
              "cylinder diameter; [H] 1.5 cm, [S] 1.5 cm small / 3 cm large; the gripper takes at most 40 mm")
        .real("height", &ObjectKind::height, 0.02, Bounds::closed(0.005, 0.06), "m",
              "cylinder height; both papers 2 cm")
        .real("mass", &ObjectKind::mass, 0.003, Bounds::closed(0.0005, 1.0), "kg",
              "3 g: a 1.5 x 2 cm wooden peg; liftable vs too heavy emerges from mass vs robot.arm_torque")
        .text("surface", &ObjectKind::surface, "plain", {"striped", "plain"},
              "camera look: striped = checker of stripes (both edge orientations), plain = uniform")
        .real("texture", &ObjectKind::texture, 0.0, Bounds::closed(0, 1), "1",
              "stripe contrast of a striped surface (0 = uniform white; ignored for plain). [H]: plain objects are white or only slightly textured: model the latter as striped with a small texture")
        .boolean("conductive", &ObjectKind::conductive, false,
                 "the gripper's conductivity sensor reads high on it ([H] wrapped in metal wire)");
    return t;
  }();
  return table;
}

ObjectKind make_kind(std::string name, int count, double diameter, double mass, std::string surface,
                     double texture, bool conductive) {
  ObjectKind k = object_kind_table().defaults();
  k.name = std::move(name);
  k.count = count;
  k.diameter = diameter;
  k.mass = mass;
  k.surface = std::move(surface);
  k.texture = texture;
  k.conductive = conductive;
  return k;
}

std::vector<ObjectKind> default_objects_h() {
  return {make_kind("conductive", 20, 0.015, 0.003, "striped", 0.9, true),
          make_kind("plain", 20, 0.015, 0.003, "plain", 0.0, false)};
}

std::vector<ObjectKind> default_objects_s() {
  // large: 60 g (e.g. a weighted peg): needs ~0.018 N m at the gripper lever, the arm has 0.010
  return {make_kind("small", 20, 0.015, 0.003, "plain", 0.0, false),
          make_kind("large", 20, 0.030, 0.060, "plain", 0.0, false)};
}

const ParamTable<WorldParams>& world_param_table() {
  static const ParamTable<WorldParams> table = [] {
    using P = WorldParams;
    ParamTable<P> t;
    // arena
    t.real("arena.size", &P::arena_size, 1.0, Bounds::closed(0.3, 5), "m", "both papers: 100 cm x 100 cm floor")
        .real("arena.wall_height", &P::wall_height, 0.08, Bounds::closed(0.01, 0.5), "m", "both papers: 8 cm walls")
        .real("arena.wall_thickness", &P::wall_thickness, 0.01, Bounds::closed(0.002, 0.1), "m",
              "only the inner faces matter; 1 cm keeps the wall boxes well conditioned")
        .real("arena.min_spacing", &P::min_spacing, 0.04, Bounds::closed(0, 0.3), "m",
              "free gap between objects at placement: keeps them from forming clusters (ODE cost grows with "
              "the cube of an island) and lets the robot pass between most pairs")
        .real("arena.wall_margin", &P::wall_margin, 0.03, Bounds::closed(0, 0.3), "m",
              "free gap to the walls at placement so objects can be circled and approached")
        .real("arena.robot_clearance", &P::robot_clearance, 0.05, Bounds::closed(0, 0.5), "m",
              "free gap between a new object and the robot's body + gripper reach")
        .boolean("arena.respawn_collected", &P::respawn_collected, true,
                 "collected objects reappear elsewhere, so the supply never runs out ([H] counts encounters)")
        .real("arena.nest_x", &P::nest_x, 0.12, Bounds::closed(0, 5), "m", "nest centre near a corner ([S])")
        .real("arena.nest_y", &P::nest_y, 0.12, Bounds::closed(0, 5), "m", "nest centre near a corner ([S])")
        .real("arena.nest_radius", &P::nest_radius, 0.08, Bounds::closed(0, 1), "m",
              "no object is placed in the nest")
        .real("arena.light_height", &P::light_height, 0.1, Bounds::closed(0, 2), "m",
              "lamp above the nest, above the walls so it lights the whole arena")
        .real("arena.light_intensity", &P::light_intensity, 0.2, Bounds::closed(0, 1e4), "m2",
              "lamp irradiance L at 1 m (L = intensity cos / d^2); sensors respond as L/(1+L), so a gradient "
              "remains from the far corner (~15 %) to the nest (~90 %)")
        // physics
        .real("physics.dt", &P::dt, 0.01, Bounds::closed(0.001, 0.02), "s",
              "physics substep; 10 ms is stable with servo stops + fudge 0.1 and the fixed-joint grasp and "
              "keeps a control step under 150 us; 5 ms passes the same motion tests at ~1.8x the cost")
        .real("physics.control_dt", &P::control_dt, 0.1, Bounds::closed(0.001, 1), "s",
              "one control step; a Khepera's sensor/motor loop runs at about 10 Hz; multiple of dt")
        .real("physics.erp", &P::erp, 0.2, Bounds::closed(0, 1), "1", "ODE default, worked (PITFALLS)")
        .real("physics.cfm", &P::cfm, 1e-6, Bounds::closed(0, 1), "1", "worked at this scale (PITFALLS)")
        .real("physics.soft_erp", &P::soft_erp, 0.5, Bounds::closed(0, 1), "1", "contact ERP (PITFALLS)")
        .real("physics.soft_cfm", &P::soft_cfm, 1e-4, Bounds::closed(0, 1), "1", "contact CFM (PITFALLS)")
        .real("physics.surface_layer", &P::surface_layer, 0.0005, Bounds::closed(0, 0.005), "m",
              "allowed penetration; damps contact jitter")
        .real("physics.max_correcting_vel", &P::max_correcting_vel, 0.1, Bounds::closed(0, 10), "m/s",
              "limits contact pop-out speed")
        .real("physics.mu_wheel", &P::mu_wheel, 1.0, Bounds::closed(0, 10), "1", "rubber tyre on floor")
        .real("physics.mu_object", &P::mu_object, 0.5, Bounds::closed(0, 10), "1",
              "wood/plastic on floor and on each other: pushed objects slide, not roll away")
        .real("physics.mu_finger", &P::mu_finger, 1.0, Bounds::closed(0, 10), "1", "rubber finger pads")
        .real("physics.autodisable_linear", &P::autodisable_linear, 0.005, Bounds::closed(0, 1), "m/s",
              "resting objects sleep (PITFALLS: the big saving)")
        .real("physics.autodisable_angular", &P::autodisable_angular, 0.05, Bounds::closed(0, 10), "rad/s",
              "resting objects sleep")
        .integer("physics.autodisable_steps", &P::autodisable_steps, 10, Bounds::closed(1, 1000), "substeps",
                 "idle substeps before an object sleeps")
        .real("physics.upright_tolerance", &P::upright_tolerance, 0.5, Bounds::closed(0, 1.2), "rad",
              "cylinders tilted less than this get 4 rim-point floor contacts (ODE's own collider gives 1 "
              "contact beyond 4.5e-4 rad and resting cylinders rock and topple)")
        .boolean("physics.rest_arm", &P::rest_arm, true,
                 "an arm-gripper at rest (at its commanded pose for physics.autodisable_steps substeps, open, "
                 "untouched) rides on the chassis as one body until a command or a contact moves it: the robot "
                 "island loses 3 bodies and 3 motorised joints, the dense LCP ~2.5x smaller (docs/world.md)")
        .real("physics.rest_arm_angle", &P::rest_arm_angle, 0.01, Bounds::closed(0, 0.2), "rad",
              "the arm counts as at rest within this of its commanded angle (0.6 degrees)")
        .real("physics.rest_finger_gap", &P::rest_finger_gap, 0.0002, Bounds::closed(0, 0.005), "m",
              "the fingers count as at rest within this of their commanded travel")
        // robot
        .boolean("robot.start_random", &P::start_random, true,
                 "seeded random start pose; false = robot.start_x/y/heading")
        .real("robot.start_x", &P::start_x, 0.5, Bounds::closed(0, 5), "m", "start position if not random")
        .real("robot.start_y", &P::start_y, 0.5, Bounds::closed(0, 5), "m", "start position if not random")
        .real("robot.start_heading", &P::start_heading, 0.0, Bounds::closed(-7, 7), "rad",
              "start heading if not random")
        .real("robot.body_mass", &P::body_mass, 0.07, Bounds::closed(0.01, 1), "kg", "Khepera base, 70 g")
        .real("robot.turret_mass", &P::turret_mass, 0.03, Bounds::closed(0, 1), "kg",
              "gripper turret electronics, carried on the chassis (a heavy arm tips the robot)")
        .real("robot.wheel_mass", &P::wheel_mass, 0.003, Bounds::closed(0.0005, 0.1), "kg", "each wheel")
        .real("robot.arm_mass", &P::arm_mass, 0.004, Bounds::closed(0.0005, 0.1), "kg", "arm and hand")
        .real("robot.finger_mass", &P::finger_mass, 0.001, Bounds::closed(0.0002, 0.05), "kg", "each finger")
        .real("robot.wheel_radius", &P::wheel_radius, 0.008, Bounds::closed(0.003, 0.03), "m",
              "Khepera wheel, 16 mm diameter")
        .real("robot.wheel_base", &P::wheel_base, 0.053, Bounds::closed(0.02, 0.054), "m",
              "Khepera axle length 53 mm; wheels stay inside the 55 mm body")
        .real("robot.wheel_torque", &P::wheel_torque, 0.005, Bounds::closed(1e-5, 1), "N m",
              "stall force ~1.2 N for both wheels: pushes a 3 g peg easily, a 60 g peg slowly")
        .real("robot.max_wheel_speed", &P::max_wheel_speed, 0.6, Bounds::closed(0.01, 2), "m/s",
              "Khepera top speed ~0.6-1 m/s; commands are clamped")
        .real("robot.arm_torque", &P::arm_torque, 0.005, Bounds::closed(1e-5, 1), "N m",
              "bounded arm motor; decides liftable: the lever is 18 mm lowered, 32 mm horizontal, so pegs up "
              "to ~10 g lift all the way (12 g stalls part-way), pegs over ~20 g cannot leave the floor")
        .real("robot.arm_gain", &P::arm_gain, 5.0, Bounds::closed(0.1, 100), "1/s", "arm position servo gain")
        .real("robot.arm_max_speed", &P::arm_max_speed, 1.5, Bounds::closed(0.1, 20), "rad/s",
              "arm servo speed limit: about 3 s from bottom back to bottom forward")
        .real("robot.gripper_force", &P::gripper_force, 0.3, Bounds::closed(0.001, 10), "N",
              "finger motor force bound")
        .real("robot.gripper_gain", &P::gripper_gain, 10.0, Bounds::closed(0.1, 200), "1/s",
              "finger position servo gain")
        .real("robot.gripper_max_speed", &P::gripper_max_speed, 0.03, Bounds::closed(0.001, 1), "m/s",
              "finger speed limit: ~0.7 s open to closed, slow enough not to pass an object in one substep")
        .real("robot.finger_coupling", &P::finger_coupling, 10.0, Bounds::closed(0, 200), "1/s",
              "couples the fingers so they do not drift sideways with the object (PITFALLS)")
        .real("robot.release_margin", &P::release_margin, 20, Bounds::closed(1, 255), "raw",
              "the grasp (fixed joint) is released when the gripper target is this far more open than the grip")
        // sensors
        .real("sensors.ir_range", &P::ir_range, 0.04, Bounds::closed(0.005, 0.2), "m",
              "Khepera IR: ~40 mm range (both papers)")
        .real("sensors.ir_height", &P::ir_height, 0.012, Bounds::closed(0.001, 0.03), "m",
              "beam height: below the 2 cm object tops")
        .real("sensors.ir_exponent", &P::ir_exponent, 2.0, Bounds::closed(0.5, 5), "1",
              "reading 1023 (1 - d/range)^e: steep near the body like reflected IR")
        .real("sensors.ir_integrate", &P::ir_integrate, 0, Bounds::closed(0, 1), "1",
              "share of the reading that is the sensitivity-weighted mean over the cone's beams instead of "
              "its strongest beam: reflected light summed over the cone, so a wide object reads higher than "
              "a narrow one at the same distance (0: the strongest beam only)")
        .real("sensors.ir_cone", &P::ir_cone, 0.35, Bounds::closed(0, 1.2), "rad",
              "half-power angle of the IR cone: 17 beams over +-2 ir_cone with Gaussian sensitivity "
              "2^-(angle/ir_cone)^2 (1/2 at ir_cone; the old 5 beams' weights are its samples): smooth "
              "for an object drifting across the cone, no blind spot for a 1.5 cm peg beside the body")
        .real("sensors.ir_noise_sd", &P::ir_noise_sd, 10, Bounds::closed(0, 300), "raw",
              "Khepera IR readings jitter by ~1 %; noise only in range so 0 still means nothing")
        .real("sensors.ambient_base", &P::ambient_base, 20, Bounds::closed(0, 1023), "raw", "room darkness")
        .real("sensors.ambient_noise_sd", &P::ambient_noise_sd, 3, Bounds::closed(0, 300), "raw",
              "ambient sensor noise")
        .real("sensors.conductivity_error_prob", &P::conductivity_error_prob, 0.05, Bounds::closed(0, 1), "1",
              "a contact episode (object entering the fingers) reads the wrong class with this probability; "
              "[H] attributes late explorations to sensor errors")
        .real("sensors.weight_full_scale", &P::weight_full_scale, 0.05, Bounds::closed(1e-4, 10), "N",
              "lifted load that reads 255 (a 3 g peg reads ~150)")
        .real("sensors.encoder_tick", &P::encoder_tick, 0.00008, Bounds::closed(1e-6, 0.01), "m",
              "Khepera encoders: 0.08 mm of wheel travel per tick")
        // camera
        .real("camera.height", &P::camera_height, 0.03, Bounds::closed(0.005, 0.2), "m",
              "level camera 3 cm up (a 2 cm peg's top is 1 cm below it)")
        .real("camera.horizon_row", &P::camera_horizon_row, robot::kDefaultHorizonRow, Bounds::closed(0, 120), "row",
              "image row of the horizon; the lens is shifted down (25: the image spans 17 deg up to 50 deg down) so "
              "the top of a 2 cm peg shows from 1 mm beyond the body's front on (10: touching it, but more "
              "trials end at the step cap); 60 = a centred lens, which shows it only from 0.6 cm beyond the front on")
        .real("camera.forward", &P::camera_forward, 0.02, Bounds::closed(-0.03, 0.03), "m",
              "camera ahead of the robot centre")
        .real("camera.pixel_noise_sd", &P::pixel_noise_sd, 2, Bounds::closed(0, 50), "raw",
              "sensor noise per pixel after averaging ([H] averages 640x480 to 160x120)")
        .real("camera.object_albedo", &P::object_albedo, 235, Bounds::closed(0, 255), "raw",
              "white objects: clearly brighter than floor and walls ([H] attention finds bright spots)")
        .real("camera.stripe_depth", &P::stripe_depth, 0.7, Bounds::closed(0, 1), "1",
              "dark stripes at 1 - depth*texture: striped objects stay brighter than the walls")
        .integer("camera.stripe_sectors", &P::stripe_sectors, 16, Bounds::closed(2, 64), "1",
                 "stripes around the circumference (vertical edges); even")
        .integer("camera.stripe_bands", &P::stripe_bands, 6, Bounds::closed(1, 32), "1",
                 "bands over the height (horizontal edges); sectors x bands = checker")
        .real("camera.wall_level", &P::wall_level, 90, Bounds::closed(0, 255), "raw", "grey walls")
        .real("camera.floor_level", &P::floor_level, 55, Bounds::closed(0, 255), "raw", "dark floor")
        .real("camera.background_level", &P::background_level, 25, Bounds::closed(0, 255), "raw",
              "room above the walls")
        .real("camera.shade_distance", &P::shade_distance, 1.5, Bounds::closed(0.01, 100), "m",
              "brightness x 1/(1 + d/shade_distance): nearer surfaces brighter");
    return t;
  }();
  return table;
}

WorldParams default_world_params() { return world_param_table().defaults(); }

void validate(const WorldParams& p, const std::vector<ObjectKind>& kinds) {
  std::string problems;
  for (const auto& s : world_param_table().specs())
    if (auto e = s.check(world_param_table().get(p, s.key)); !e.empty()) problems += s.key + ": " + e + "\n";
  const double ratio = p.control_dt / p.dt;
  if (std::fabs(ratio - std::round(ratio)) > 1e-9 * ratio || std::round(ratio) < 1)
    problems += fmt::format("physics.control_dt = {} must be a whole multiple of physics.dt = {}\n",
                            p.control_dt, p.dt);
  if (p.nest_x > p.arena_size || p.nest_y > p.arena_size)
    problems += "arena.nest_x/nest_y must lie inside the arena\n";
  if (p.stripe_sectors % 2 != 0) problems += "camera.stripe_sectors must be even\n";
  if (p.max_wheel_speed / p.wheel_radius * p.dt > 2.5)
    problems += "robot.max_wheel_speed / robot.wheel_radius * physics.dt must stay below 2.5 rad (encoder unwrapping)\n";
  if (!p.start_random && (p.start_x < 0.05 || p.start_y < 0.05 || p.start_x > p.arena_size - 0.05 ||
                          p.start_y > p.arena_size - 0.05))
    problems += "robot.start_x/start_y must be at least 5 cm from the walls\n";
  for (const auto& k : kinds) {
    for (const auto& s : object_kind_table().specs())
      if (auto e = s.check(object_kind_table().get(k, s.key)); !e.empty())
        problems += fmt::format("objects.{}.{}: {}\n", k.name, s.key, e);
  }
  // random placement jams near 55 % cover (random sequential adsorption of discs): refuse well before
  double cover = 0;
  int count = 0;
  for (const auto& k : kinds) {
    cover += k.count * geometry::kPi * std::pow(k.diameter / 2 + p.min_spacing / 2, 2);
    count += k.count;
  }
  const double floor = std::pow(std::max(0.0, p.arena_size - 2 * p.wall_margin), 2);
  if (cover > 0.45 * floor)
    problems += fmt::format(
        "objects: {} objects with their arena.min_spacing cover {:.1f} % of the free floor (at most 45 % can be "
        "placed at random): lower objects.*.count or arena.min_spacing, or raise arena.size\n",
        count, 100 * cover / std::max(floor, 1e-12));
  if (!problems.empty()) throw std::invalid_argument(problems);
}

}  // namespace categorize::world
