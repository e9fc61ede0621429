// A person in a room as a Kinect v1 sees the whole view, for the code that works on full
// frames (the runtime's foreground cut and floor finder, the live-loop tests): the floor
// under the person's feet, a back wall, furniture standing on the floor, maybe a second
// person, through the same sensor model as the training frames (kinect_depth.h). The frame
// comes as depth in mm and as the raw 11-bit disparity the sensor sends (kNoReading where it
// has no reading), with what each pixel shows and the first person's labelled frame.
#pragma once

#include <cstdint>
#include <vector>

#include "tracker/depth_camera.h"
#include "tracker/labelled_frame.h"
#include "tracker/synthetic/body_shape.h"
#include "tracker/synthetic/kinect_depth.h"
#include "tracker/synthetic/posing.h"
#include "tracker/synthetic/training_frames.h"

namespace puppet::trainer::tracker::synthetic {

// A box standing on the floor (world, posing.h): its footprint's centre, its size along its
// own x (across), y (up) and z (deep), turned about the vertical.
struct Furniture {
  double x_mm = 0, z_mm = 3000;
  formats::Vec3 size_mm{800, 800, 600};
  SinCos yaw{};
};

struct ScenePerson {
  BodyShape body;
  Joints joints{};  // camera space (posing.h, place)
};

struct SceneLayout {
  SensorPose sensor;
  bool back_wall = true;
  double wall_distance_mm = 4500;  // ahead of the sensor, world
  std::vector<Furniture> furniture;
  std::vector<ScenePerson> people;  // the first is the one `SceneFrame::person` labels
};

enum class SceneThing : std::uint8_t { Nothing, Floor, Wall, Furniture, Person, OtherPerson };

struct SceneFrame {
  int width = 0, height = 0;
  std::vector<std::uint16_t> depth_mm;  // 0 where no reading
  std::vector<std::uint16_t> raw;       // 11-bit disparity, kNoReading where no reading
  std::vector<SceneThing> what;         // what the pixel's ray hit (readings or not)
  LabelledFrame person;  // the first person's pixels with a reading, labelled, as a cut leaves them
  SceneLayout layout;
};

SceneFrame render_scene(const SceneLayout& layout, const DepthCamera& camera,
                        const SensorSettings& sensor, RandomStream& random);

// Scenes sampled like the training frames: the recipe's poses, bodies, placement and sensor,
// a back wall 0.5 to 3 m behind the person, up to `furniture` boxes, and with chance
// `second_person` another person.
struct SceneRecipe {
  SyntheticRecipe frames;
  int furniture = 3;
  double second_person = 0.3;
};

// Scene `index` of the recipe (deterministic in the recipe's seed and the index).
SceneFrame render_scene_frame(const SceneRecipe& recipe, const PoseSet& poses,
                              const std::vector<BodyShape>& bodies, std::size_t index);

}  // namespace puppet::trainer::tracker::synthetic
