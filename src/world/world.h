// src/world/world.h: the simulated world of both papers: a 1 m x 1 m arena with walls, cylindrical
// objects, a nest light, and one Khepera with arm-gripper, IR, ambient, encoders and a forward
// camera. The physics is ODE (hidden behind a pimpl; no ODE type appears here). The models never
// include this file: they see only robot::Observation / robot::Command (src/robot/interface.h).
// The experiment harness uses the ground-truth accessors for scoring and logging only.
//
// Frames and units: SI inside (m, s, kg, rad). World frame: floor z = 0, arena x, y in [0, size],
// heading 0 = +x, counter-clockwise positive. Robot frame: x forward, y left, z up.
// Raw scales (0..255, 0..1023) exist only in the Observation / Command.
#pragma once
#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/params.h"
#include "robot/interface.h"

namespace categorize::world {

// One kind of object, declared in config under [objects.NAME]. Liftable vs too heavy is not a flag:
// it emerges from `mass` against the arm's bounded motor torque (robot.arm_torque).
struct ObjectKind {
  std::string name;            // table name, e.g. "conductive", "plain", "small", "large"
  int count = 0;               // how many are placed, 1
  double diameter = 0.015;     // m
  double height = 0.02;        // m
  double mass = 0.003;         // kg
  std::string surface;         // "striped" or "plain"
  double texture = 0;          // stripe contrast 0..1 (0 = uniform white)
  bool conductive = false;     // the conductivity sensor reads high on it
};
const ParamTable<ObjectKind>& object_kind_table();  // field keys: "count", "diameter", ... (no prefix)
// A kind with the given fields (height 2 cm, as every object of both papers).
ObjectKind make_kind(std::string name, int count, double diameter, double mass, std::string surface, double texture,
                     bool conductive);
std::vector<ObjectKind> default_objects_h();  // [H]: 20 "conductive" striped + 20 "plain" white, 1.5 x 2 cm, 3 g
std::vector<ObjectKind> default_objects_s();  // [S]: 20 "small" 1.5 cm (3 g) + 20 "large" 3 cm (60 g)

// All world parameters; keys, defaults, units, ranges and reasons are in world_param_table()
// (and docs/world.md). Immutable once a World is built.
struct WorldParams {
  // arena.*
  double arena_size;          // m, side of the square floor
  double wall_height;         // m
  double wall_thickness;      // m
  double min_spacing;         // m, free gap between object surfaces at placement
  double wall_margin;         // m, free gap between an object and a wall at placement
  double robot_clearance;     // m, free gap between robot (incl. gripper reach) and objects at placement
  bool respawn_collected;     // a collected object reappears at a fresh free place
  double nest_x, nest_y;      // m, nest (home base) centre; the light stands above it
  double nest_radius;         // m, no object is placed inside
  double light_height;        // m, height of the nest lamp
  double light_intensity;     // m^2, lamp irradiance at 1 m (relative units)
  // physics.*
  double dt;                  // s, physics substep
  double control_dt;          // s, one control step ("step")
  double erp, cfm;            // ODE global error reduction, constraint force mixing
  double soft_erp, soft_cfm;  // contact softness
  double surface_layer;       // m
  double max_correcting_vel;  // m/s
  double mu_wheel;            // wheel-floor friction
  double mu_object;           // friction of object-floor, object-object, body contacts
  double mu_finger;           // finger-object friction
  double autodisable_linear;  // m/s
  double autodisable_angular; // rad/s
  int autodisable_steps;      // substeps
  double upright_tolerance;   // rad, custom 4-rim-point floor contact for cylinders within this tilt
  bool rest_arm;              // an arm-gripper at rest rides on the chassis as one body
  double rest_arm_angle;      // rad, arm within this of its commanded angle counts as at rest
  double rest_finger_gap;     // m, fingers within this of their commanded travel count as at rest
  // robot.*
  bool start_random;          // random start pose (seeded) instead of start_x/y/heading
  double start_x, start_y, start_heading;  // m, m, rad
  double body_mass;           // kg, Khepera base
  double turret_mass;         // kg, gripper turret electronics carried on the chassis
  double wheel_mass;          // kg, each
  double arm_mass;            // kg
  double finger_mass;         // kg, each
  double wheel_radius;        // m
  double wheel_base;          // m, distance between the wheel contact points
  double wheel_torque;        // N m, motor torque bound (dParamFMax)
  double max_wheel_speed;     // m/s, command clamp
  double arm_torque;          // N m, arm motor torque bound: decides liftable vs too heavy
  double arm_gain;            // 1/s, arm servo vel = clamp(gain*(target-pos), +-max)
  double arm_max_speed;       // rad/s
  double gripper_force;       // N, finger motor force bound
  double gripper_gain;        // 1/s
  double gripper_max_speed;   // m/s
  double finger_coupling;     // 1/s, v_i += coupling*(p_other - p_i)
  double release_margin;      // raw 0..255: glue released when target opens this far past the grip
  // sensors.*
  double ir_range;            // m, reading 0 beyond
  double ir_height;           // m, height of the IR beams
  double ir_exponent;         // 1, reading = 1023 (1 - d/range)^exponent
  double ir_integrate;        // 1, share of the reading that is the cone-weighted mean over beams (0: the peak beam)
  double ir_cone;             // rad, half-power angle of the emission cone (17 beams over +-2 ir_cone)
  double ir_noise_sd;         // raw, Gaussian, added to readings in range
  double ambient_base;        // raw, ambient reading in the dark
  double ambient_noise_sd;    // raw
  double conductivity_error_prob;  // 1, probability that a contact episode reads the wrong class
  double weight_full_scale;   // N, lifted load that reads 255
  double encoder_tick;        // m of wheel surface per tick
  // camera.*
  double camera_height;       // m, above the floor
  double camera_forward;      // m, ahead of the robot centre
  double camera_horizon_row;  // image row of the horizon (60 = a centred lens; less = looks down)
  double pixel_noise_sd;      // raw 0..255, Gaussian-like per pixel
  double object_albedo;       // raw, white object seen at 0 m
  double stripe_depth;        // 1, dark stripe brightness = 1 - stripe_depth*texture
  int stripe_sectors;         // stripes around the circumference (even)
  int stripe_bands;           // bands over the height
  double wall_level;          // raw
  double floor_level;         // raw
  double background_level;    // raw, above the walls
  double shade_distance;      // m, brightness falls as 1/(1 + d/shade_distance)
};
const ParamTable<WorldParams>& world_param_table();  // keys "arena.", "physics.", "robot.", "sensors.", "camera."
WorldParams default_world_params();
// Throws std::invalid_argument listing every inconsistency (e.g. control_dt not a multiple of dt).
void validate(const WorldParams&, const std::vector<ObjectKind>&);

struct Pose {
  double x = 0, y = 0, heading = 0;  // m, m, rad (0 = +x, counter-clockwise)
};
struct ObjectState {
  int kind = 0;                // index into kinds()
  double x = 0, y = 0, z = 0;  // m, centre of mass
  bool present = true;         // false once collected without respawn
  bool upright = true;         // axis within physics.upright_tolerance of vertical
};

// ODE messages (e.g. "LCP internal error") are counted, not printed.
long ode_message_count();

// One trial's world. Not copyable; one thread at a time (any thread).
class World {
 public:
  World(const WorldParams&, std::vector<ObjectKind> kinds, std::uint64_t seed);
  // Placement (objects, start pose, respawns) from `layout_seed`, sensor noise from `seed`.
  World(const WorldParams&, std::vector<ObjectKind> kinds, std::uint64_t seed, std::uint64_t layout_seed);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  const robot::Observation& observation() const;  // readings after the last step (valid after construction)
  void step(const robot::Command&);               // one control step: substeps + all sensors + camera
  // Off for a model that never reads the image (e.g. [S]'s IR-only robot): step() then skips the
  // camera and observation().camera stays black (all 0); switched on, the image is back after the
  // next step. Nothing else changes (the camera has its own noise stream). On by default.
  void set_camera(bool on);

  // ground truth: for the experiment harness only (scoring / logging), never given to a model
  Pose robot_pose() const;
  double robot_tilt() const;           // rad, chassis axis from vertical (tipping check)
  const std::vector<ObjectState>& objects() const;
  const std::vector<ObjectKind>& kinds() const;
  const WorldParams& params() const;
  int object_between_fingers() const;  // index the optical barrier senses, or -1
  int held_object() const;             // index glued in the closed gripper, or -1
  bool held_object_lifted() const;     // held and clear of the floor
  bool arm_resting() const;            // the arm (and the fingers) ride on the chassis (physics.rest_arm)
  bool fingers_resting() const;        // the fingers ride on the arm
  void take_held_object();             // "collected": respawn or remove (arena.respawn_collected)
  void place_robot(Pose);              // tests: moves the robot rigidly (arm, fingers, held object)
  void place_object(int index, double x, double y);  // tests: upright at (x, y), at rest
  long steps() const;
  double time() const;
  std::uint64_t state_hash() const;    // FNV over robot/object poses and all sensor readings

  // benchmarks: one physics substep under the last command (no sensors, time does not advance),
  // and one full sensor + camera read without physics. Trials use step() only.
  void physics_substep_for_benchmark();
  void sense_for_benchmark();

  // for the snapshot writer: beam end points of the last IR read (world m), (kIrCount x 2 points)
  struct IrBeam { double x0, y0, x1, y1; };
  const std::array<IrBeam, robot::kIrCount>& ir_beams() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

// RAII for dInitODE2 / dCloseODE in main (one per process, before any World, outlive all).
class OdeLibrary {
 public:
  OdeLibrary();
  ~OdeLibrary();
  OdeLibrary(const OdeLibrary&) = delete;
  OdeLibrary& operator=(const OdeLibrary&) = delete;
};

// Writes camera.png (160x120), fovea.png (20x20 at the eye, 8x nearest), arena.png (top view) and
// sensors.csv (key,value rows) into out_dir (created if missing). Throws std::runtime_error.
void write_snapshot(World&, const std::filesystem::path& out_dir);

// The fixed command sequence of `categorize snapshot --steps N`: lower the arm, open the gripper,
// eye centred, drive slowly forward, curving a little.
robot::Command scripted_command(long step);

}  // namespace categorize::world
