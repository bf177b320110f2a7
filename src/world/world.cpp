// src/world/world.cpp: the ODE world: arena, objects, Khepera body with wheels, casters, arm and
// gripper, contacts, grasping, placement, and the step loop that runs physics substeps and then
// all sensors (sensing.cpp). Physics settings follow /work/shared/PITFALLS.md (dWorldStep, one
// self-threaded implementation per world, custom 4-rim-point cylinder floor contact, auto-disable,
// fixed-joint grasp, bounded arm torque, message handler).
#include "world/world.h"

#include <ode/ode.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdarg>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "core/hash.h"
#include "world/robot_geometry.h"
#include "world/sensing.h"

namespace categorize::world {

namespace {
using geometry::kPi;
constexpr int kMaxContacts = 8;

// random streams of one world
constexpr std::uint64_t kStreamPlacement = 1, kStreamIr = 2, kStreamAmbient = 3, kStreamCamera = 4,
                        kStreamConductivity = 5;

std::atomic<long> g_ode_messages{0};
void count_message(int, const char*, va_list) { g_ode_messages.fetch_add(1, std::memory_order_relaxed); }
void install_message_handler() {
  static std::once_flag once;
  std::call_once(once, [] { dSetMessageHandler(&count_message); });
}

// --- small rotation helpers on ODE's padded row-major dMatrix3 (element (i, j) at [4 i + j]) ---
void rot_z(dMatrix3 R, double a) {
  dRFromAxisAndAngle(R, 0, 0, 1, a);
}
void mul33(dMatrix3 out, const dReal* A, const dReal* B) {
  dMatrix3 t;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) t[4 * i + j] = A[4 * i] * B[j] + A[4 * i + 1] * B[4 + j] + A[4 * i + 2] * B[8 + j];
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) out[4 * i + j] = t[4 * i + j];
    out[4 * i + 3] = 0;
  }
}
void apply(const dReal* R, const double v[3], double out[3]) {
  for (int i = 0; i < 3; ++i) out[i] = R[4 * i] * v[0] + R[4 * i + 1] * v[1] + R[4 * i + 2] * v[2];
}
double wrap_angle(double a) {
  while (a > kPi) a -= 2 * kPi;
  while (a < -kPi) a += 2 * kPi;
  return a;
}

// what a geom is, stored as its data pointer
enum class Part { ground, wall, object, chassis, caster, wheel, arm, finger };
struct Tag {
  Part part;
  int index;  // object index, wheel / finger side (0 left, 1 right)
};
bool is_robot(Part p) { return p == Part::chassis || p == Part::caster || p == Part::wheel || p == Part::arm || p == Part::finger; }
}  // namespace

long ode_message_count() { return g_ode_messages.load(); }

OdeLibrary::OdeLibrary() {
  dInitODE2(0);
  dAllocateODEDataForThread(dAllocateMaskAll);
  install_message_handler();
}
OdeLibrary::~OdeLibrary() { dCloseODE(); }

struct World::Impl {
  WorldParams p;
  std::vector<ObjectKind> kinds;
  Rng place_rng, ir_rng, ambient_rng, camera_rng, cond_rng;
  std::thread::id thread;

  dWorldID world = nullptr;
  dSpaceID space = nullptr;
  dJointGroupID contacts = nullptr;
  dThreadingImplementationID threading = nullptr;
  dGeomID ground = nullptr;
  std::array<dGeomID, 4> walls{};

  struct Obj {
    dBodyID body;
    dGeomID geom;
    double r, h;
    Tag tag;
  };
  std::vector<Obj> objs;
  std::vector<ObjectState> states;

  // robot
  dBodyID chassis = nullptr, arm = nullptr;
  std::array<dBodyID, 2> wheel{}, finger{};
  dGeomID chassis_geom = nullptr, arm_link = nullptr, hand = nullptr;
  std::array<dGeomID, 2> caster{}, wheel_geom{}, finger_geom{};
  dJointID arm_joint = nullptr;
  std::array<dJointID, 2> wheel_joint{}, finger_joint{};
  Tag ground_tag{Part::ground, 0}, wall_tag{Part::wall, 0}, chassis_tag{Part::chassis, 0}, arm_tag{Part::arm, 0};
  std::array<Tag, 2> caster_tag{{{Part::caster, 0}, {Part::caster, 1}}};
  std::array<Tag, 2> wheel_tag{{{Part::wheel, 0}, {Part::wheel, 1}}};
  std::array<Tag, 2> finger_tag{{{Part::finger, 0}, {Part::finger, 1}}};

  // grasp
  dJointID glue = nullptr;
  dJointFeedback glue_feedback{};
  int held = -1;
  double grip_raw = 0;
  std::array<int, 2> touch{{-1, -1}};  // object each finger touches in this substep

  // resting parts (physics.rest_arm): the fingers on the arm, the arm (with them) on the chassis
  struct Rest {
    std::array<dBodyID, 2> parts{};  // the first n are used
    std::array<dJointID, 2> joints{};
    int n = 0;
    dBodyID carrier = nullptr;
    bool on = false;
    int count = 0;       // substeps the parts have been still
    double target = 0;   // the command they rest at
    dMass carrier_mass{};  // the carrier's mass without them
    std::array<double[3], 2> offset{};   // part positions in the carrier's frame
    std::array<dMatrix3, 2> rotation{};  // part rotations relative to the carrier
  };
  Rest finger_rest, arm_rest;
  bool arm_touched = false, fingers_touched = false;  // contacts in this substep

  // commands held during a control step
  std::array<double, 2> wheel_omega{};  // rad/s
  double arm_target = 0;                // hinge angle, rad
  double finger_target = 0;             // finger travel, m (0 open)
  double gripper_target_raw = 0;

  // sensors
  robot::Observation obs;
  std::vector<detail::SceneObject> scene_objects;
  std::vector<double> kind_texture;  // (kinds) stripe contrast seen by the camera, 0 for plain
  detail::CameraScratch camera;
  detail::IrResult ir;
  std::array<double, 2> wheel_travel{};     // rad, unwrapped
  std::array<double, 2> wheel_last_angle{};
  int between = -1;
  int cond_episode_object = -1;
  bool cond_wrong = false;
  double weight_force = 0;  // N, mean over the last control step

  long steps = 0;
  double time = 0;
  int substeps = 1;
  bool camera_on = true;

  Impl(const WorldParams& params, std::vector<ObjectKind> k, std::uint64_t seed, std::uint64_t layout_seed)
      : p(params),
        kinds(std::move(k)),
        place_rng(stream_seed(layout_seed, kStreamPlacement)),
        ir_rng(stream_seed(seed, kStreamIr)),
        ambient_rng(stream_seed(seed, kStreamAmbient)),
        camera_rng(stream_seed(seed, kStreamCamera)),
        cond_rng(stream_seed(seed, kStreamConductivity)),
        camera(params) {}

  // ---------------------------------------------------------------- construction
  void build() {
    dAllocateODEDataForThread(dAllocateMaskAll);
    install_message_handler();
    thread = std::this_thread::get_id();
    substeps = static_cast<int>(std::lround(p.control_dt / p.dt));

    world = dWorldCreate();
    dWorldSetGravity(world, 0, 0, -9.81);
    dWorldSetERP(world, p.erp);
    dWorldSetCFM(world, p.cfm);
    dWorldSetContactSurfaceLayer(world, p.surface_layer);
    dWorldSetContactMaxCorrectingVel(world, p.max_correcting_vel);
    dWorldSetAutoDisableFlag(world, 1);
    dWorldSetAutoDisableLinearThreshold(world, p.autodisable_linear);
    dWorldSetAutoDisableAngularThreshold(world, p.autodisable_angular);
    dWorldSetAutoDisableSteps(world, p.autodisable_steps);
    dWorldSetAutoDisableTime(world, 0);
    dWorldSetAutoDisableAverageSamplesCount(world, 1);
    threading = dThreadingAllocateSelfThreadedImplementation();
    dWorldSetStepThreadingImplementation(world, dThreadingImplementationGetFunctions(threading), threading);
    space = dSweepAndPruneSpaceCreate(nullptr, dSAP_AXES_XYZ);
    contacts = dJointGroupCreate(0);

    // floor (not in the space: collided against it in floor_pass) and walls
    ground = dCreatePlane(nullptr, 0, 0, 1, 0);
    dGeomSetData(ground, &ground_tag);
    const double S = p.arena_size, T = p.wall_thickness, H = p.wall_height;
    const double centres[4][2] = {{S / 2, -T / 2}, {S / 2, S + T / 2}, {-T / 2, S / 2}, {S + T / 2, S / 2}};
    for (int i = 0; i < 4; ++i) {
      const bool along_x = i < 2;
      walls[i] = dCreateBox(space, along_x ? S + 2 * T : T, along_x ? T : S + 2 * T, H);
      dGeomSetPosition(walls[i], centres[i][0], centres[i][1], H / 2);
      dGeomSetData(walls[i], &wall_tag);
    }

    Pose start{p.start_x, p.start_y, p.start_heading};
    if (p.start_random) {
      start.x = place_rng.uniform(0.1, S - 0.1);
      start.y = place_rng.uniform(0.1, S - 0.1);
      start.heading = place_rng.uniform(-kPi, kPi);
    }
    build_robot(start);

    // objects, kind by kind, each at a seeded free place
    int total = 0;
    for (const auto& k : kinds) total += k.count;
    objs.reserve(total);
    states.reserve(total);
    scene_objects.resize(total);
    for (const auto& k : kinds) kind_texture.push_back(k.surface == "striped" ? k.texture : 0.0);
    for (int ki = 0; ki < static_cast<int>(kinds.size()); ++ki) {
      const ObjectKind& k = kinds[ki];
      for (int n = 0; n < k.count; ++n) {
        const int index = static_cast<int>(objs.size());
        Obj o{};
        o.r = k.diameter / 2;
        o.h = k.height;
        o.tag = {Part::object, index};
        o.body = dBodyCreate(world);
        dMass m;
        dMassSetCylinderTotal(&m, k.mass, 3, o.r, o.h);
        dBodySetMass(o.body, &m);
        o.geom = dCreateCylinder(space, o.r, o.h);
        dGeomSetBody(o.geom, o.body);
        objs.push_back(o);
        dGeomSetData(objs.back().geom, &objs.back().tag);
        states.push_back({ki, 0, 0, 0, true, true});
        double x = 0, y = 0;
        if (!free_place(index, x, y))
          throw std::runtime_error("world: cannot place object " + std::to_string(n) + " of kind '" + k.name +
                                   "': arena too crowded for arena.min_spacing / counts");
        put_object(index, x, y, place_rng.uniform(-kPi, kPi));
      }
    }
    if (p.pixel_noise_sd > 0) camera.fill_noise_pool(camera_rng);
    update_states();
    sense();
  }

  void build_robot(Pose start) {
    using namespace geometry;
    const double wr = p.wheel_radius;
    const double chassis_kg = p.body_mass + p.turret_mass;
    dMatrix3 Rh;
    rot_z(Rh, start.heading);
    // robot frame -> world
    auto to_world = [&](const double local[3], double out[3]) {
      apply(Rh, local, out);
      out[0] += start.x;
      out[1] += start.y;
    };
    auto place = [&](dBodyID b, const double local[3], const dReal* Rlocal) {
      double w[3];
      to_world(local, w);
      dBodySetPosition(b, w[0], w[1], w[2]);
      dMatrix3 R;
      mul33(R, Rh, Rlocal);
      dBodySetRotation(b, R);
      dBodySetAutoDisableFlag(b, 0);
    };
    dMatrix3 I;
    dRSetIdentity(I);

    // chassis: the Khepera base + turret as one cylinder; two frictionless casters
    chassis = dBodyCreate(world);
    {
      dMass m;
      dMassSetCylinderTotal(&m, chassis_kg, 3, kBodyRadius, kChassisHeight);
      dBodySetMass(chassis, &m);
      const double c[3] = {0, 0, kChassisBottom + kChassisHeight / 2};
      place(chassis, c, I);
      chassis_geom = dCreateCylinder(space, kBodyRadius, kChassisHeight);
      dGeomSetBody(chassis_geom, chassis);
      dGeomSetData(chassis_geom, &chassis_tag);
      for (int i = 0; i < 2; ++i) {
        caster[i] = dCreateSphere(space, kCasterRadius);
        dGeomSetBody(caster[i], chassis);
        dGeomSetOffsetPosition(caster[i], i == 0 ? kCasterX : -kCasterX, 0,
                               kCasterRadius + kCasterLift - c[2]);
        dGeomSetData(caster[i], &caster_tag[i]);
      }
    }
    // wheels: spheres (as ODE's demo_buggy) on hinges about the robot's y axis; positive = forward
    for (int i = 0; i < 2; ++i) {
      const double side = i == 0 ? 1 : -1;  // left wheel at +y
      wheel[i] = dBodyCreate(world);
      dMass m;
      dMassSetSphereTotal(&m, p.wheel_mass, wr);
      dBodySetMass(wheel[i], &m);
      const double c[3] = {0, side * p.wheel_base / 2, wr};
      place(wheel[i], c, I);
      wheel_geom[i] = dCreateSphere(space, wr);
      dGeomSetBody(wheel_geom[i], wheel[i]);
      dGeomSetData(wheel_geom[i], &wheel_tag[i]);
      wheel_joint[i] = dJointCreateHinge(world, nullptr);
      dJointAttach(wheel_joint[i], wheel[i], chassis);
      double w[3];
      to_world(c, w);
      dJointSetHingeAnchor(wheel_joint[i], w[0], w[1], w[2]);
      const double ay[3] = {0, 1, 0};
      double a[3];
      apply(Rh, ay, a);
      dJointSetHingeAxis(wheel_joint[i], a[0], a[1], a[2]);
      dJointSetHingeParam(wheel_joint[i], dParamFMax, p.wheel_torque);
      wheel_last_angle[i] = 0;
    }

    // arm and fingers: laid out lowered (q = 0) in the robot frame, then turned about the pivot to
    // the build pose q = kArmBuildQ (straight up), where the hinge angle is 0.
    dMatrix3 Rq;  // rotation about -y by the build angle
    dRFromAxisAndAngle(Rq, 0, -1, 0, kArmBuildQ);
    auto arm_frame = [&](const double lowered[3], double out[3]) {
      const double rel[3] = {lowered[0] - kPivot[0], lowered[1] - kPivot[1], lowered[2] - kPivot[2]};
      apply(Rq, rel, out);
      for (int i = 0; i < 3; ++i) out[i] += kPivot[i];
    };
    arm = dBodyCreate(world);
    {
      dMass m;
      dMassSetBoxTotal(&m, p.arm_mass, 0.02, 0.02, 0.02);
      dBodySetMass(arm, &m);
      double c[3];
      arm_frame(kArmCom, c);
      place(arm, c, Rq);
      // geoms: the link from the pivot toward the gripper, and the hand crossbar carrying the fingers
      arm_link = dCreateBox(space, kLinkLength, kLinkWidth, kLinkThickness);
      dGeomSetBody(arm_link, arm);
      const double link_angle = std::atan2(kHandCentre[2] - kPivot[2], kHandCentre[0] - kPivot[0]);
      const double link_c[3] = {kPivot[0] + kLinkLength / 2 * std::cos(link_angle), 0,
                                kPivot[2] + kLinkLength / 2 * std::sin(link_angle)};
      dGeomSetOffsetPosition(arm_link, link_c[0] - kArmCom[0], link_c[1] - kArmCom[1], link_c[2] - kArmCom[2]);
      dMatrix3 Rl;
      dRFromAxisAndAngle(Rl, 0, 1, 0, -link_angle);  // link box x along the pivot -> hand direction
      dGeomSetOffsetRotation(arm_link, Rl);
      dGeomSetData(arm_link, &arm_tag);
      hand = dCreateBox(space, kHandSize[0], kHandSize[1], kHandSize[2]);
      dGeomSetBody(hand, arm);
      dGeomSetOffsetPosition(hand, kHandCentre[0] - kArmCom[0], kHandCentre[1] - kArmCom[1],
                             kHandCentre[2] - kArmCom[2]);
      dGeomSetData(hand, &arm_tag);
    }
    arm_joint = dJointCreateHinge(world, nullptr);
    dJointAttach(arm_joint, arm, chassis);
    {
      double w[3];
      to_world(kPivot, w);
      dJointSetHingeAnchor(arm_joint, w[0], w[1], w[2]);
      const double ay[3] = {0, -1, 0};
      double a[3];
      apply(Rh, ay, a);
      dJointSetHingeAxis(arm_joint, a[0], a[1], a[2]);
      dJointSetHingeParam(arm_joint, dParamLoStop, -kArmBuildQ - 0.03);
      dJointSetHingeParam(arm_joint, dParamHiStop, kArmSpanQ - kArmBuildQ + 0.03);
      dJointSetHingeParam(arm_joint, dParamFudgeFactor, 0.1);
      dJointSetHingeParam(arm_joint, dParamFMax, p.arm_torque);
    }
    for (int i = 0; i < 2; ++i) {
      const double side = i == 0 ? 1 : -1;
      finger[i] = dBodyCreate(world);
      dMass m;
      dMassSetBoxTotal(&m, p.finger_mass, kFingerSize[0], kFingerSize[1], kFingerSize[2]);
      dBodySetMass(finger[i], &m);
      const double lowered[3] = {kGripCentre[0], side * (kFingerOpen + kFingerSize[1] / 2), kFingerCentreZ};
      double c[3];
      arm_frame(lowered, c);
      place(finger[i], c, Rq);
      finger_geom[i] = dCreateBox(space, kFingerSize[0], kFingerSize[1], kFingerSize[2]);
      dGeomSetBody(finger_geom[i], finger[i]);
      dGeomSetData(finger_geom[i], &finger_tag[i]);
      finger_joint[i] = dJointCreateSlider(world, nullptr);
      dJointAttach(finger_joint[i], finger[i], arm);
      const double closing[3] = {0, -side, 0};  // positive slider position = closing
      double a[3];
      apply(Rh, closing, a);
      dJointSetSliderAxis(finger_joint[i], a[0], a[1], a[2]);
      dJointSetSliderParam(finger_joint[i], dParamLoStop, -0.0005);
      dJointSetSliderParam(finger_joint[i], dParamHiStop, kFingerTravel + 0.0005);
      dJointSetSliderParam(finger_joint[i], dParamFudgeFactor, 0.1);
      dJointSetSliderParam(finger_joint[i], dParamFMax, p.gripper_force);
    }
    arm_target = 0;  // hold the build pose until the first command
    finger_rest.parts = {finger[0], finger[1]};
    finger_rest.joints = {finger_joint[0], finger_joint[1]};
    finger_rest.n = 2;
    finger_rest.carrier = arm;
    arm_rest.parts = {arm, nullptr};
    arm_rest.joints = {arm_joint, nullptr};
    arm_rest.n = 1;
    arm_rest.carrier = chassis;
  }

  ~Impl() {
    if (contacts) dJointGroupDestroy(contacts);
    if (space) dSpaceDestroy(space);  // destroys the geoms in it
    if (ground) dGeomDestroy(ground);
    if (world) dWorldDestroy(world);
    if (threading) dThreadingFreeImplementation(threading);
  }

  // ---------------------------------------------------------------- placement
  // A free place for object `index` against the robot, the nest, the walls and the other present
  // objects (all but itself); false if none after many draws.
  bool free_place(int index, double& x, double& y) {
    const double r = objs[index].r, S = p.arena_size;
    const double lo = p.wall_margin + r, hi = S - p.wall_margin - r;
    if (hi <= lo) return false;
    const dReal* c = dBodyGetPosition(chassis);
    const double robot_keep = geometry::kReach + p.robot_clearance + r;
    for (int attempt = 0; attempt < 20000; ++attempt) {
      x = place_rng.uniform(lo, hi);
      y = place_rng.uniform(lo, hi);
      if (std::hypot(x - c[0], y - c[1]) < robot_keep) continue;
      if (std::hypot(x - p.nest_x, y - p.nest_y) < p.nest_radius + r) continue;
      bool ok = true;
      for (int j = 0; j < static_cast<int>(objs.size()) && ok; ++j) {
        if (j == index || !states[j].present) continue;
        const dReal* q = dBodyGetPosition(objs[j].body);
        ok = std::hypot(x - q[0], y - q[1]) >= r + objs[j].r + p.min_spacing;
      }
      if (ok) return true;
    }
    return false;
  }

  void put_object(int index, double x, double y, double yaw) {
    Obj& o = objs[index];
    dBodySetPosition(o.body, x, y, o.h / 2);
    dMatrix3 R;
    rot_z(R, yaw);
    dBodySetRotation(o.body, R);
    dBodySetLinearVel(o.body, 0, 0, 0);
    dBodySetAngularVel(o.body, 0, 0, 0);
    dGeomEnable(o.geom);
    dBodyEnable(o.body);  // a moved disabled body would float (PITFALLS)
    states[index].present = true;
  }

  void release() {
    if (glue) dJointDestroy(glue);
    glue = nullptr;
    held = -1;
  }

  // ---------------------------------------------------------------- contacts
  static void near_callback(void* data, dGeomID g1, dGeomID g2) {
    static_cast<Impl*>(data)->collide(g1, g2);
  }

  void collide(dGeomID g1, dGeomID g2) {
    const Tag* t1 = static_cast<const Tag*>(dGeomGetData(g1));
    const Tag* t2 = static_cast<const Tag*>(dGeomGetData(g2));
    // order: the static / robot part second where possible
    if (t1->part == Part::ground || t1->part == Part::wall || (is_robot(t1->part) && t2->part == Part::object)) {
      std::swap(g1, g2);
      std::swap(t1, t2);
    }
    const Part a = t1->part, b = t2->part;
    if ((a == Part::ground || a == Part::wall) && (b == Part::ground || b == Part::wall)) return;
    if (is_robot(a) && is_robot(b)) return;
    const bool b_static = b == Part::ground || b == Part::wall;
    // wheels and casters touch only the floor
    if ((a == Part::wheel || a == Part::caster || b == Part::wheel || b == Part::caster) && b != Part::ground)
      return;
    dBodyID b1 = dGeomGetBody(g1), b2 = dGeomGetBody(g2);
    if (a == Part::object) {
      if (!states[t1->index].present) return;
      if (held == t1->index && is_robot(b)) return;  // glued: no robot-object contacts
      const bool awake1 = dBodyIsEnabled(b1);
      if (b == Part::ground && !awake1) return;  // asleep on the floor: not simulated, no contacts needed
      if (!b_static) {
        // a resting part is disabled but moves with the robot
        const bool resting_part = (b == Part::finger && finger_rest.on) || (b == Part::arm && arm_rest.on);
        const bool awake2 = resting_part || dBodyIsEnabled(b2);
        if (!awake1 && !awake2) return;  // both asleep
        // wake a sleeping object now, in the pair pass, so the floor pass (run after it) gives it
        // its floor contacts in this same substep (PITFALLS: woken bodies without them fall through)
        if (!awake1 || !awake2) {
          dContactGeom probe[1];
          if (dCollide(g1, g2, 1, probe, sizeof(dContactGeom)) > 0) {
            dBodyEnable(b1);
            if (!resting_part) dBodyEnable(b2);  // a resting arm wakes in substep(), with its joints
          }
        }
      }
    }
    dContact c[kMaxContacts];
    double mu = p.mu_object;
    if (a == Part::wheel) mu = p.mu_wheel;
    if (a == Part::caster) mu = 0;
    if (b == Part::finger || a == Part::finger) mu = p.mu_finger;
    int n = 0;
    if (b == Part::ground && (a == Part::object || a == Part::chassis) &&
        (n = rim_contacts(g1, c)) >= 0) {
      // custom upright cylinder-floor contact (n may be 0: not touching)
    } else {
      n = dCollide(g1, g2, kMaxContacts, &c[0].geom, sizeof(dContact));
    }
    if (n <= 0) return;
    if (a == Part::arm || b == Part::arm) arm_touched = true;
    if (a == Part::finger || b == Part::finger) fingers_touched = true;
    if (a == Part::object && b == Part::finger) touch[t2->index] = t1->index;
    for (int i = 0; i < n; ++i) {
      c[i].surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
      c[i].surface.mu = mu;
      c[i].surface.soft_erp = p.soft_erp;
      c[i].surface.soft_cfm = p.soft_cfm;
      dJointID j = dJointCreateContact(world, contacts, &c[i]);
      dJointAttach(j, b1, b_static ? nullptr : b2);
    }
  }

  // 4 rim points on the lower face of an upright-ish cylinder (the lowest rim point and its
  // neighbours at 90 degrees); -1 if tilted beyond the tolerance (then ODE's collider is used).
  int rim_contacts(dGeomID g, dContact* c) {
    const dReal* pos = dGeomGetPosition(g);
    const dReal* R = dGeomGetRotation(g);
    dReal radius, length;
    dGeomCylinderGetParams(g, &radius, &length);
    double ax[3] = {R[2], R[6], R[10]};  // cylinder axis (body z) in world
    if (ax[2] < 0)
      for (double& v : ax) v = -v;
    if (ax[2] < std::cos(p.upright_tolerance)) return -1;
    // lower face centre
    const double bc[3] = {pos[0] - ax[0] * length / 2, pos[1] - ax[1] * length / 2, pos[2] - ax[2] * length / 2};
    if (bc[2] > radius) return 0;  // quick reject: clearly above the floor
    double u[3], v[3];
    const double horiz = std::hypot(ax[0], ax[1]);
    if (horiz < 0.01) {  // nearly upright: the body's own x / y axes
      u[0] = R[0], u[1] = R[4], u[2] = R[8];
    } else {  // downhill direction in the face plane: -(z - ax (ax . z))
      u[0] = ax[0] * ax[2], u[1] = ax[1] * ax[2], u[2] = ax[2] * ax[2] - 1;
      const double n = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
      for (double& e : u) e /= n;
    }
    v[0] = ax[1] * u[2] - ax[2] * u[1];
    v[1] = ax[2] * u[0] - ax[0] * u[2];
    v[2] = ax[0] * u[1] - ax[1] * u[0];
    int n = 0;
    const double sgn[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
    for (const auto& s : sgn) {
      const double q[3] = {bc[0] + radius * (s[0] * u[0] + s[1] * v[0]), bc[1] + radius * (s[0] * u[1] + s[1] * v[1]),
                           bc[2] + radius * (s[0] * u[2] + s[1] * v[2])};
      if (q[2] > 0) continue;
      dContactGeom& cg = c[n].geom;
      cg.pos[0] = q[0], cg.pos[1] = q[1], cg.pos[2] = q[2];
      cg.normal[0] = 0, cg.normal[1] = 0, cg.normal[2] = 1;  // pushes the cylinder (body 1) up
      cg.depth = -q[2];
      cg.g1 = g;
      cg.g2 = ground;
      cg.side1 = cg.side2 = -1;
      ++n;
    }
    return n;
  }

  // ---------------------------------------------------------------- step
  double finger_pos(int i) const { return dJointGetSliderPosition(finger_joint[i]); }
  double gripper_raw() const {
    return std::clamp(255 * 0.5 * (finger_pos(0) + finger_pos(1)) / geometry::kFingerTravel, 0.0, 255.0);
  }
  double arm_q() const { return dJointGetHingeAngle(arm_joint) + geometry::kArmBuildQ; }

  void apply_command(const robot::Command& cmd) {
    for (int i = 0; i < 2; ++i)
      wheel_omega[i] = std::clamp(cmd.wheel_speed[i], -p.max_wheel_speed, p.max_wheel_speed) / p.wheel_radius;
    const double arm_raw = std::clamp(cmd.arm, 0.0, 255.0);
    arm_target = (1 - arm_raw / 255) * geometry::kArmSpanQ - geometry::kArmBuildQ;  // hinge angle
    gripper_target_raw = std::clamp(cmd.gripper, 0.0, 255.0);
    finger_target = gripper_target_raw / 255 * geometry::kFingerTravel;
    obs.eye[0] = std::clamp(cmd.eye[0], robot::kFoveaSize / 2, robot::kCameraWidth - robot::kFoveaSize / 2);
    obs.eye[1] = std::clamp(cmd.eye[1], robot::kFoveaSize / 2, robot::kCameraHeight - robot::kFoveaSize / 2);
    if (held >= 0 && gripper_target_raw < grip_raw - p.release_margin) release();
  }

  void drive_motors() {
    for (int i = 0; i < 2; ++i) dJointSetHingeParam(wheel_joint[i], dParamVel, wheel_omega[i]);
    const double a = dJointGetHingeAngle(arm_joint);
    dJointSetHingeParam(arm_joint, dParamVel, std::clamp(p.arm_gain * (arm_target - a), -p.arm_max_speed, p.arm_max_speed));
    const double s0 = finger_pos(0), s1 = finger_pos(1);
    for (int i = 0; i < 2; ++i) {
      const double s = i == 0 ? s0 : s1, other = i == 0 ? s1 : s0;
      double v = std::clamp(p.gripper_gain * (finger_target - s), -p.gripper_max_speed, p.gripper_max_speed) +
                 p.finger_coupling * (other - s);
      if (held >= 0) v = 0;  // glued: the fingers hold their place
      dJointSetSliderParam(finger_joint[i], dParamVel, v);
    }
  }

  // glue when both fingers touch the same object while the gripper is commanded closed further
  void try_grasp() {
    if (held >= 0 || touch[0] < 0 || touch[0] != touch[1]) return;
    const double mean = 0.5 * (finger_pos(0) + finger_pos(1));
    if (finger_target <= mean + 1e-4) return;
    held = touch[0];
    glue = dJointCreateFixed(world, nullptr);
    dJointAttach(glue, arm, objs[held].body);
    dJointSetFixed(glue);
    dJointSetFeedback(glue, &glue_feedback);
    glue_feedback = {};
    grip_raw = gripper_raw();
    dBodyEnable(objs[held].body);
  }

  // the floor against every enabled geom of the space, in the space's order: what
  // dSpaceCollide2(ground, space) does (same calls, same contact order), without its AABB tests
  // against the infinite plane, and walls and sleeping objects skipped before the callback
  void floor_pass() {
    dSpaceClean(space);  // dSpaceCollide2 cleans too: the geom order is then that of its loop
    const int n = dSpaceGetNumGeoms(space);
    for (int i = 0; i < n; ++i) {
      const dGeomID g = dSpaceGetGeom(space, i);
      if (!dGeomIsEnabled(g)) continue;
      const Tag* t = static_cast<const Tag*>(dGeomGetData(g));
      if (t->part == Part::wall || (t->part == Part::object && !dBodyIsEnabled(dGeomGetBody(g)))) continue;
      collide(g, ground);
    }
  }

  // ---------------------------------------------------------------- resting arm-gripper
  // Fingers at their commanded travel and untouched for physics.autodisable_steps substeps rest on
  // the arm; an arm at its commanded angle, untouched, with the fingers resting, rests on the
  // chassis. Resting parts' bodies and joints are disabled and carried rigidly by their carrier,
  // which takes their mass and inertia (about its origin; their weight is applied where they are).
  // A changed command or any contact wakes them before the physics step.
  void rest(Rest& r, double target) {
    r.on = true;
    r.target = target;
    dBodyGetMass(r.carrier, &r.carrier_mass);
    dMass m = r.carrier_mass;
    const dReal* c = dBodyGetPosition(r.carrier);
    const dReal* Rc = dBodyGetRotation(r.carrier);
    for (int k = 0; k < r.n; ++k) {
      const dReal* q = dBodyGetPosition(r.parts[k]);
      const double d[3] = {q[0] - c[0], q[1] - c[1], q[2] - c[2]};
      dMultiply1_331(r.offset[k], Rc, d);                                // Rc^T d
      dMultiply1_333(r.rotation[k], Rc, dBodyGetRotation(r.parts[k]));  // Rc^T Rb
      dMass part;
      dBodyGetMass(r.parts[k], &part);
      dMassRotate(&part, r.rotation[k]);
      dMassTranslate(&part, r.offset[k][0], r.offset[k][1], r.offset[k][2]);
      dMassAdd(&m, &part);
      dBodyDisable(r.parts[k]);
      dJointDisable(r.joints[k]);
    }
    m.c[0] = m.c[1] = m.c[2] = 0;  // ODE wants the centre of mass at the body origin
    dBodySetMass(r.carrier, &m);
  }

  void carry(const Rest& r) {
    const dReal* c = dBodyGetPosition(r.carrier);
    const dReal* Rc = dBodyGetRotation(r.carrier);
    for (int k = 0; k < r.n; ++k) {
      double d[3];
      dMultiply0_331(d, Rc, r.offset[k]);
      dMatrix3 R;
      dMultiply0_333(R, Rc, r.rotation[k]);
      dBodySetPosition(r.parts[k], c[0] + d[0], c[1] + d[1], c[2] + d[2]);
      dBodySetRotation(r.parts[k], R);
    }
  }

  void wake(Rest& r) {
    r.on = false;
    r.count = 0;
    dBodySetMass(r.carrier, &r.carrier_mass);
    const dReal* c = dBodyGetPosition(r.carrier);
    const dReal* v = dBodyGetLinearVel(r.carrier);
    const dReal* w = dBodyGetAngularVel(r.carrier);
    for (int k = 0; k < r.n; ++k) {
      const dReal* q = dBodyGetPosition(r.parts[k]);
      const double d[3] = {q[0] - c[0], q[1] - c[1], q[2] - c[2]};
      dBodySetLinearVel(r.parts[k], v[0] + w[1] * d[2] - w[2] * d[1], v[1] + w[2] * d[0] - w[0] * d[2],
                        v[2] + w[0] * d[1] - w[1] * d[0]);
      dBodySetAngularVel(r.parts[k], w[0], w[1], w[2]);
      dBodyEnable(r.parts[k]);
      dJointEnable(r.joints[k]);
    }
  }

  // the resting parts' weight where they are, instead of at their carrier's origin
  void weigh_resting_parts() {
    if (!finger_rest.on) return;
    const dBodyID carrier = arm_rest.on ? chassis : arm;
    const dReal* o = dBodyGetPosition(carrier);
    const double g = 9.81;
    auto weigh = [&](dBodyID b, double mass) {
      const dReal* q = dBodyGetPosition(b);
      dBodyAddForceAtPos(carrier, 0, 0, -mass * g, q[0], q[1], q[2]);
      dBodyAddForceAtPos(carrier, 0, 0, mass * g, o[0], o[1], o[2]);
    };
    for (dBodyID f : finger) weigh(f, p.finger_mass);
    if (arm_rest.on) weigh(arm, p.arm_mass);
  }

  void update_rest() {
    if (!p.rest_arm || held >= 0) return;
    if (!finger_rest.on) {
      const bool still = !fingers_touched && std::fabs(finger_pos(0) - finger_target) <= p.rest_finger_gap &&
                         std::fabs(finger_pos(1) - finger_target) <= p.rest_finger_gap;
      finger_rest.count = still ? finger_rest.count + 1 : 0;
      if (finger_rest.count >= p.autodisable_steps) rest(finger_rest, finger_target);
    } else if (!arm_rest.on) {
      const bool still = !arm_touched && std::fabs(dJointGetHingeAngle(arm_joint) - arm_target) <= p.rest_arm_angle;
      arm_rest.count = still ? arm_rest.count + 1 : 0;
      if (arm_rest.count >= p.autodisable_steps) rest(arm_rest, arm_target);
    }
  }

  // one physics substep; returns the vertical force the grasp exerts on the held object (N)
  double substep() {
    drive_motors();
    touch = {-1, -1};
    arm_touched = fingers_touched = false;
    dSpaceCollide(space, this, &near_callback);
    floor_pass();
    const bool fingers_wake = finger_rest.on && (fingers_touched || finger_target != finger_rest.target);
    if (arm_rest.on && (fingers_wake || arm_touched || arm_target != arm_rest.target)) wake(arm_rest);
    if (fingers_wake) wake(finger_rest);
    try_grasp();
    weigh_resting_parts();
    dWorldStep(world, p.dt);
    dJointGroupEmpty(contacts);
    if (arm_rest.on) carry(arm_rest);
    if (finger_rest.on) carry(finger_rest);
    update_rest();
    for (int i = 0; i < 2; ++i) {
      const double a = dJointGetHingeAngle(wheel_joint[i]);
      wheel_travel[i] += wrap_angle(a - wheel_last_angle[i]);
      wheel_last_angle[i] = a;
    }
    return held >= 0 ? glue_feedback.f2[2] : 0.0;
  }

  void step(const robot::Command& cmd) {
    if (std::this_thread::get_id() != thread) {
      dAllocateODEDataForThread(dAllocateMaskAll);
      thread = std::this_thread::get_id();
    }
    apply_command(cmd);
    double force = 0;
    for (int s = 0; s < substeps; ++s) force += substep();
    weight_force = held >= 0 ? force / substeps : 0;
    ++steps;
    time = steps * p.control_dt;
    update_states();
    sense();
  }

  // ---------------------------------------------------------------- ground truth
  void update_states() {
    const double cos_tol = std::cos(p.upright_tolerance);
    for (std::size_t i = 0; i < objs.size(); ++i) {
      if (!states[i].present) continue;
      const dReal* q = dBodyGetPosition(objs[i].body);
      const dReal* R = dBodyGetRotation(objs[i].body);
      states[i].x = q[0], states[i].y = q[1], states[i].z = q[2];
      states[i].upright = std::fabs(R[10]) >= cos_tol;
    }
  }

  Pose robot_pose() const {
    const dReal* q = dBodyGetPosition(chassis);
    const dReal* R = dBodyGetRotation(chassis);
    return {q[0], q[1], std::atan2(R[4], R[0])};
  }

  bool held_lifted() const {
    if (held < 0) return false;
    dReal aabb[6];
    dGeomGetAABB(objs[held].geom, aabb);
    return aabb[4] > 0.002;
  }

  // the optical barrier: 9 points on the line between the finger centres, tested inside each object
  int barrier_object() const {
    const dReal* f0 = dBodyGetPosition(finger[0]);
    const dReal* f1 = dBodyGetPosition(finger[1]);
    const double mx = 0.5 * (f0[0] + f1[0]), my = 0.5 * (f0[1] + f1[1]);
    int best = -1;
    double best_d = 1e9;
    for (std::size_t i = 0; i < objs.size(); ++i) {
      if (!states[i].present) continue;
      const dReal* q = dBodyGetPosition(objs[i].body);
      const double d = std::hypot(q[0] - mx, q[1] - my);
      if (d > objs[i].r + 0.03 || d >= best_d) continue;
      const dReal* R = dBodyGetRotation(objs[i].body);
      for (int k = 1; k < 10; ++k) {
        const double t = k / 10.0;
        const double w[3] = {f0[0] + t * (f1[0] - f0[0]) - q[0], f0[1] + t * (f1[1] - f0[1]) - q[1],
                             f0[2] + t * (f1[2] - f0[2]) - q[2]};
        // local = R^T w
        const double lx = R[0] * w[0] + R[4] * w[1] + R[8] * w[2];
        const double ly = R[1] * w[0] + R[5] * w[1] + R[9] * w[2];
        const double lz = R[2] * w[0] + R[6] * w[1] + R[10] * w[2];
        if (std::fabs(lz) <= objs[i].h / 2 && lx * lx + ly * ly <= objs[i].r * objs[i].r) {
          best = static_cast<int>(i);
          best_d = d;
          break;
        }
      }
    }
    return best;
  }

  // ---------------------------------------------------------------- sensors
  void sense() {
    const Pose rp = robot_pose();
    int n = 0;
    for (std::size_t i = 0; i < objs.size(); ++i) {
      if (!states[i].present) continue;
      const dReal* q = dBodyGetPosition(objs[i].body);
      const dReal* R = dBodyGetRotation(objs[i].body);
      dReal aabb[6];
      dGeomGetAABB(objs[i].geom, aabb);
      scene_objects[n++] = {q[0], q[1], objs[i].r, aabb[4], aabb[5], camera_on ? std::atan2(R[4], R[0]) : 0.0,
                            kind_texture[states[i].kind], static_cast<int>(i)};
    }
    detail::Scene scene{p.arena_size, p.wall_height, scene_objects.data(), n};
    detail::read_ir(p, scene, rp.x, rp.y, rp.heading, geometry::kBodyRadius, ir_rng, ir);
    obs.ir = ir.reading;
    detail::read_ambient(p, rp.x, rp.y, rp.heading, geometry::kBodyRadius, geometry::kAmbientHeight, ambient_rng,
                         obs.ambient);
    obs.arm = std::clamp(255 * (1 - arm_q() / geometry::kArmSpanQ), 0.0, 255.0);
    obs.gripper = gripper_raw();
    between = barrier_object();
    obs.barrier = between >= 0 ? 255 : 0;
    // conductivity: one draw per contact episode (an object entering the fingers)
    if (between != cond_episode_object) {
      cond_episode_object = between;
      cond_wrong = between >= 0 && p.conductivity_error_prob > 0 && cond_rng.bernoulli(p.conductivity_error_prob);
    }
    const bool gripped = between >= 0 && (held == between || (touch[0] == between && touch[1] == between));
    obs.conductivity = gripped && (kinds[states[between].kind].conductive != cond_wrong) ? 255 : 0;
    obs.weight = held_lifted() ? std::clamp(std::round(255 * weight_force / p.weight_full_scale), 0.0, 255.0) : 0;
    for (int i = 0; i < 2; ++i) {
      obs.encoders[i] = std::llround(wheel_travel[i] * p.wheel_radius / p.encoder_tick);
      obs.wheel_speed[i] = dJointGetHingeAngleRate(wheel_joint[i]) * p.wheel_radius;
    }
    if (camera_on) {
      const double cx = rp.x + p.camera_forward * std::cos(rp.heading);
      const double cy = rp.y + p.camera_forward * std::sin(rp.heading);
      detail::render_camera(p, scene, cx, cy, rp.heading, camera_rng, camera, obs.camera.data());
    }
    obs.time = time;
  }

  // ---------------------------------------------------------------- test helpers
  void place_robot(Pose to) {
    if (arm_rest.on) wake(arm_rest);
    if (finger_rest.on) wake(finger_rest);
    const Pose from = robot_pose();
    dMatrix3 Rd;
    rot_z(Rd, to.heading - from.heading);
    auto move = [&](dBodyID b) {
      const dReal* q = dBodyGetPosition(b);
      const double rel[3] = {q[0] - from.x, q[1] - from.y, q[2]};
      double w[3];
      apply(Rd, rel, w);
      dBodySetPosition(b, w[0] + to.x, w[1] + to.y, w[2]);
      dMatrix3 R;
      mul33(R, Rd, dBodyGetRotation(b));
      dBodySetRotation(b, R);
      dBodySetLinearVel(b, 0, 0, 0);
      dBodySetAngularVel(b, 0, 0, 0);
      dBodyEnable(b);
    };
    for (dBodyID b : {chassis, wheel[0], wheel[1], arm, finger[0], finger[1]}) move(b);
    if (held >= 0) move(objs[held].body);
    update_states();
    sense();
  }
};

// ------------------------------------------------------------------ World
World::World(const WorldParams& p, std::vector<ObjectKind> kinds, std::uint64_t seed)
    : World(p, std::move(kinds), seed, seed) {}

World::World(const WorldParams& p, std::vector<ObjectKind> kinds, std::uint64_t seed, std::uint64_t layout_seed) {
  validate(p, kinds);
  impl_ = std::make_unique<Impl>(p, std::move(kinds), seed, layout_seed);
  impl_->build();
}
World::~World() = default;

const robot::Observation& World::observation() const { return impl_->obs; }
void World::step(const robot::Command& c) { impl_->step(c); }
void World::set_camera(bool on) {
  impl_->camera_on = on;
  if (!on) impl_->obs.camera.fill(0);
}
Pose World::robot_pose() const { return impl_->robot_pose(); }
double World::robot_tilt() const { return std::acos(std::clamp(dBodyGetRotation(impl_->chassis)[10], -1.0, 1.0)); }
const std::vector<ObjectState>& World::objects() const { return impl_->states; }
const std::vector<ObjectKind>& World::kinds() const { return impl_->kinds; }
const WorldParams& World::params() const { return impl_->p; }
int World::object_between_fingers() const { return impl_->between; }
int World::held_object() const { return impl_->held; }
bool World::held_object_lifted() const { return impl_->held_lifted(); }
bool World::arm_resting() const { return impl_->arm_rest.on; }
bool World::fingers_resting() const { return impl_->finger_rest.on; }
long World::steps() const { return impl_->steps; }
double World::time() const { return impl_->time; }
const std::array<World::IrBeam, robot::kIrCount>& World::ir_beams() const { return impl_->ir.beam; }

void World::take_held_object() {
  Impl& w = *impl_;
  const int i = w.held;
  if (i < 0) return;
  w.release();
  double x = 0, y = 0;
  if (w.p.respawn_collected && w.free_place(i, x, y)) {
    w.put_object(i, x, y, w.place_rng.uniform(-kPi, kPi));
  } else {  // removed from the arena
    w.states[i].present = false;
    dGeomDisable(w.objs[i].geom);
    dBodySetPosition(w.objs[i].body, -1, -1, -1);
    dBodySetLinearVel(w.objs[i].body, 0, 0, 0);
    dBodySetAngularVel(w.objs[i].body, 0, 0, 0);
    dBodyDisable(w.objs[i].body);
  }
  w.update_states();
  w.sense();
}

void World::physics_substep_for_benchmark() { impl_->substep(); }
void World::sense_for_benchmark() { impl_->sense(); }

void World::place_robot(Pose pose) { impl_->place_robot(pose); }

void World::place_object(int index, double x, double y) {
  Impl& w = *impl_;
  if (index < 0 || index >= static_cast<int>(w.objs.size())) throw std::out_of_range("place_object: bad index");
  if (w.held == index) w.release();
  w.put_object(index, x, y, 0);
  w.update_states();
  w.sense();
}

std::uint64_t World::state_hash() const {
  const Impl& w = *impl_;
  Fnv1a h;
  auto body = [&](dBodyID b) {
    h.bytes(dBodyGetPosition(b), 3 * sizeof(dReal));
    h.bytes(dBodyGetQuaternion(b), 4 * sizeof(dReal));
    h.bytes(dBodyGetLinearVel(b), 3 * sizeof(dReal));
  };
  for (dBodyID b : {w.chassis, w.wheel[0], w.wheel[1], w.arm, w.finger[0], w.finger[1]}) body(b);
  for (std::size_t i = 0; i < w.objs.size(); ++i) {
    h.value(w.states[i].present);
    body(w.objs[i].body);
  }
  const robot::Observation& o = w.obs;
  h.value(o.ir).value(o.ambient).value(o.arm).value(o.gripper).value(o.barrier).value(o.conductivity);
  h.value(o.weight).value(o.encoders).value(o.wheel_speed).value(o.eye).value(o.camera).value(o.time);
  h.value(w.steps).value(w.held).value(w.arm_rest.on).value(w.finger_rest.on);
  return h.digest();
}

robot::Command scripted_command(long step) {
  robot::Command c;
  c.arm = 150;  // raised, ahead of vertical
  c.gripper = 0;
  const long phase = step % 100;
  if (phase < 80) {
    c.wheel_speed = {0.04, 0.036};  // slowly forward, curving right a little
  } else {
    c.wheel_speed = {0.03, -0.03};  // turn on the spot
  }
  return c;
}

}  // namespace categorize::world
