// src/world/snapshot.cpp: writes what the robot sees and where everything is, for people:
// camera.png, fovea.png, arena.png (top view) and sensors.csv.
#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "world/robot_geometry.h"
#include "world/world.h"

namespace categorize::world {

namespace {
void write_png(const std::filesystem::path& path, const cv::Mat& m) {
  bool ok = false;
  try {
    ok = cv::imwrite(path.string(), m);
  } catch (const cv::Exception& e) {
    throw std::runtime_error(fmt::format("snapshot: cannot write {}: {}", path.string(), e.what()));
  }
  if (!ok) throw std::runtime_error(fmt::format("snapshot: cannot write {}", path.string()));
}
}  // namespace

void write_snapshot(World& w, const std::filesystem::path& out_dir) {
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec || !std::filesystem::is_directory(out_dir))
    throw std::runtime_error(fmt::format("snapshot: cannot create directory {}: {}", out_dir.string(),
                                         ec ? ec.message() : "not a directory"));
  const robot::Observation& o = w.observation();

  // camera and fovea
  cv::Mat camera(robot::kCameraHeight, robot::kCameraWidth, CV_8UC1, const_cast<std::uint8_t*>(o.camera.data()));
  write_png(out_dir / "camera.png", camera);
  const int f = robot::kFoveaSize;
  cv::Mat fovea;
  cv::resize(camera(cv::Rect(o.eye[0] - f / 2, o.eye[1] - f / 2, f, f)), fovea, cv::Size(8 * f, 8 * f), 0, 0,
             cv::INTER_NEAREST);
  write_png(out_dir / "fovea.png", fovea);

  // top view: 2 mm per pixel, y up
  const WorldParams& p = w.params();
  const int N = 500, margin = 10;
  const double scale = N / p.arena_size;
  auto px = [&](double x, double y) {
    return cv::Point(margin + static_cast<int>(std::lround(x * scale)),
                     margin + N - static_cast<int>(std::lround(y * scale)));
  };
  cv::Mat arena(N + 2 * margin, N + 2 * margin, CV_8UC3, cv::Scalar(70, 70, 70));
  cv::rectangle(arena, px(0, p.arena_size), px(p.arena_size, 0), cv::Scalar(225, 225, 225), cv::FILLED);
  cv::circle(arena, px(p.nest_x, p.nest_y), static_cast<int>(p.nest_radius * scale), cv::Scalar(120, 230, 255),
             cv::FILLED);
  cv::drawMarker(arena, px(p.nest_x, p.nest_y), cv::Scalar(0, 140, 255), cv::MARKER_STAR, 14, 2);
  static const cv::Scalar palette[] = {{40, 160, 40}, {40, 40, 220}, {200, 120, 20}, {160, 40, 160}, {20, 160, 200}};
  const auto& kinds = w.kinds();
  for (const auto& s : w.objects()) {
    if (!s.present) continue;
    const double r = kinds[s.kind].diameter / 2;
    const cv::Scalar col = palette[s.kind % 5];
    cv::circle(arena, px(s.x, s.y), std::max(2, static_cast<int>(std::lround(r * scale))), col,
               s.upright ? cv::FILLED : 1);
  }
  for (const auto& b : w.ir_beams()) cv::line(arena, px(b.x0, b.y0), px(b.x1, b.y1), cv::Scalar(0, 0, 255), 1);
  const Pose rp = w.robot_pose();
  const int rr = static_cast<int>(std::lround(geometry::kBodyRadius * scale));
  cv::circle(arena, px(rp.x, rp.y), rr, cv::Scalar(30, 30, 30), 2);
  cv::line(arena, px(rp.x, rp.y),
           px(rp.x + geometry::kReach * std::cos(rp.heading), rp.y + geometry::kReach * std::sin(rp.heading)),
           cv::Scalar(30, 30, 30), 2);
  // camera field of view (90 degrees), 15 cm long
  for (double a : {-0.25 * geometry::kPi, 0.25 * geometry::kPi})
    cv::line(arena, px(rp.x, rp.y), px(rp.x + 0.15 * std::cos(rp.heading + a), rp.y + 0.15 * std::sin(rp.heading + a)),
             cv::Scalar(200, 160, 0), 1);
  write_png(out_dir / "arena.png", arena);

  // every reading
  const auto csv_path = out_dir / "sensors.csv";
  std::ofstream csv(csv_path);
  if (!csv) throw std::runtime_error(fmt::format("snapshot: cannot write {}", csv_path.string()));
  csv << "key,value\n";
  csv << fmt::format("time,{:.17g}\nsteps,{}\n", o.time, w.steps());
  for (int i = 0; i < robot::kIrCount; ++i) csv << fmt::format("ir{},{:.17g}\n", i, o.ir[i]);
  for (int i = 0; i < robot::kAmbientCount; ++i) csv << fmt::format("ambient{},{:.17g}\n", i, o.ambient[i]);
  csv << fmt::format("arm,{:.17g}\ngripper,{:.17g}\nbarrier,{:.17g}\nconductivity,{:.17g}\nweight,{:.17g}\n", o.arm,
                     o.gripper, o.barrier, o.conductivity, o.weight);
  csv << fmt::format("encoder_left,{}\nencoder_right,{}\n", o.encoders[0], o.encoders[1]);
  csv << fmt::format("wheel_speed_left,{:.17g}\nwheel_speed_right,{:.17g}\n", o.wheel_speed[0], o.wheel_speed[1]);
  csv << fmt::format("eye_x,{}\neye_y,{}\n", o.eye[0], o.eye[1]);
  csv << fmt::format("truth_robot_x,{:.17g}\ntruth_robot_y,{:.17g}\ntruth_robot_heading,{:.17g}\n", rp.x, rp.y,
                     rp.heading);
  csv << fmt::format("truth_object_between_fingers,{}\ntruth_held_object,{}\ntruth_held_lifted,{}\n",
                     w.object_between_fingers(), w.held_object(), w.held_object_lifted() ? 1 : 0);
  csv << fmt::format("truth_state_hash,{:016x}\node_messages,{}\n", w.state_hash(), ode_message_count());
  csv.flush();
  if (!csv) throw std::runtime_error(fmt::format("snapshot: error writing {}", csv_path.string()));
}

}  // namespace categorize::world
