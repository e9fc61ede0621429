#include "tracker/synthetic/person_render.h"

#include "tracker/synthetic/body_volumes.h"
#include "tracker/synthetic/ray_cast.h"

namespace puppet::trainer::tracker::synthetic {

void LabelAgreement::add(const LabelAgreement& o) {
  pixels += o.pixels;
  agreeing += o.agreeing;
  adjoining += o.adjoining;
  for (std::size_t p = 0; p < shown.size(); ++p) {
    shown[p] += o.shown[p];
    agreed[p] += o.agreed[p];
  }
}

LabelledFrame render_person(const BodyShape& body, const Joints& joints, const DepthCamera& camera,
                            const SensorSettings& sensor, const FloorCut& floor,
                            RandomStream& random, LabelAgreement* agreement) {
  const std::vector<Volume> solids = body_volumes(body, joints);
  constexpr int kMargin = 3;  // the jitter's reach and a pixel more
  const PixelWindow window = window_of(solids, camera, kMargin);
  const PixelJitter jitter = make_jitter(window, sensor, random);
  DepthHits hits = empty_hits(camera, window, jitter);
  cast_solids(solids, camera, hits);
  bleed_edges(hits, sensor, random);
  const SensorImage seen = measure(hits, camera, sensor, random);

  LabelledFrame f;
  f.width = camera.width;
  f.height = camera.height;
  const std::size_t n = static_cast<std::size_t>(f.width) * static_cast<std::size_t>(f.height);
  f.depth_mm.assign(n, 0);
  f.part.assign(n, kNoPart);
  f.joints = joints;
  f.confidence.fill(1.0);
  for (int row = window.row0; row < window.row0 + window.rows; ++row) {
    for (int col = window.col0; col < window.col0 + window.cols; ++col) {
      const std::size_t i = static_cast<std::size_t>(row) * static_cast<std::size_t>(f.width) +
                            static_cast<std::size_t>(col);
      if (hits.solid[i] < 0 || seen.mm[i] == 0) continue;
      const formats::Vec3 surface = hits.ray[window.index(col, row)] * hits.depth_mm[i];
      if (formats::dot(floor.normal, surface) + floor.offset_mm < floor.height_mm) continue;
      const BodyPart part = label_point(surface, joints);
      f.depth_mm[i] = seen.mm[i];
      f.part[i] = part;
      if (agreement) {
        const Volume& v = solids[static_cast<std::size_t>(hits.solid[i])];
        const bool agrees = (v.accepts >> part) & 1u;
        ++agreement->pixels;
        ++agreement->shown[v.part];
        if (agrees) {
          ++agreement->agreeing;
          ++agreement->agreed[v.part];
        } else if ((v.adjoining >> part) & 1u) {
          ++agreement->adjoining;
        }
      }
    }
  }
  return f;
}

}  // namespace puppet::trainer::tracker::synthetic
