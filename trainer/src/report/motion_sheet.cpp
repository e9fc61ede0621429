#include "report/motion_sheet.h"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <stdexcept>

#include "image/png.h"
#include "model/joint_sets.h"
#include "skeleton/eigen_view.h"
#include "skeleton/forward_kinematics.h"

namespace puppet::trainer {
namespace {

namespace kv1 = formats::kv1;

struct Rgb {
  double r, g, b;
};
constexpr Rgb kBone{0.25, 0.27, 0.30};
constexpr Rgb kLeft{0.90, 0.45, 0.05};   // the user's left hand and what it drives
constexpr Rgb kRight{0.10, 0.40, 0.85};  // the right
constexpr Rgb kText{0.15, 0.15, 0.15};
constexpr double kSideTurn = 20 * 3.14159265358979323846 / 180;  // as the match picture turns

// A 2-D point of a drawn skeleton, and how to draw the bone that ends there.
struct Drawn {
  double x = 0, y = 0;
  int parent = -1;
  Rgb colour = kBone;
  double alpha = 1;  // fainter for the far side and for inferred joints
  bool visible = true;
  bool highlighted = false;
};

struct Extent {
  double x0 = std::numeric_limits<double>::max(), x1 = -std::numeric_limits<double>::max();
  double y0 = std::numeric_limits<double>::max(), y1 = -std::numeric_limits<double>::max();
  void add(double x, double y) {
    x0 = std::min(x0, x);
    x1 = std::max(x1, x);
    y0 = std::min(y0, y);
    y1 = std::max(y1, y);
  }
};

// The user as the sensor sees them: screen right is the sensor's right (-X), up is +Y;
// centred on the hip centre across, so a lean shows and a step aside does not leave the cell.
std::vector<Drawn> draw_user(const formats::UserFrame& f) {
  const formats::JointSet& set = formats::kinect_v1();
  std::vector<Drawn> d(set.names.size());
  const double cx = -f.position_mm[kv1::HipCenter].x;
  for (std::size_t j = 0; j < d.size(); ++j) {
    d[j].x = -f.position_mm[j].x - cx;
    d[j].y = f.position_mm[j].y;
    d[j].parent = set.parents[j];
    d[j].visible = f.state[j] != formats::TrackingState::NotTracked;
    d[j].alpha = f.state[j] == formats::TrackingState::Inferred ? 0.4 : 1;
  }
  for (int j : {kv1::ElbowLeft, kv1::WristLeft, kv1::HandLeft}) d[j].colour = kLeft;
  for (int j : {kv1::ElbowRight, kv1::WristRight, kv1::HandRight}) d[j].colour = kRight;
  for (int j : {kv1::ElbowLeft, kv1::WristLeft, kv1::HandLeft, kv1::ElbowRight, kv1::WristRight,
                kv1::HandRight}) {
    d[j].highlighted = true;
  }
  return d;
}

// Every joint at or below one of `roots` (by name).
std::vector<bool> subtree(const formats::Skeleton& s, const std::vector<std::string>& roots) {
  std::vector<bool> in(s.size(), false);
  for (std::size_t j = 0; j < s.size(); ++j) {
    const int p = s.joints[j].parent;
    in[j] = (p >= 0 && in[static_cast<std::size_t>(p)]) ||
            std::find(roots.begin(), roots.end(), s.joints[j].name) != roots.end();
  }
  return in;
}

// The character from its right side (its forward to screen right), turned a little so the
// far legs come out from behind the near ones, centred on its root across.
std::vector<Drawn> draw_character(const formats::Skeleton& s, const formats::Motion& m,
                                  std::size_t frame, const std::vector<bool>& left,
                                  const std::vector<bool>& right) {
  const Pose pose = forward_kinematics(s, m, frame);
  const Eigen::Vector3d up = to_eigen(s.body.up).normalized();
  const Eigen::Vector3d forward = to_eigen(s.body.forward).normalized();
  const Eigen::Vector3d side = up.cross(forward).normalized();  // the character's left
  const auto across = [&](const Eigen::Vector3d& p) {
    return std::cos(kSideTurn) * p.dot(forward) + std::sin(kSideTurn) * p.dot(side);
  };
  const double cx = across(pose.position[0]);
  std::vector<Drawn> d(s.size());
  for (std::size_t j = 0; j < s.size(); ++j) {
    d[j].x = across(pose.position[j]) - cx;
    d[j].y = pose.position[j].dot(up);
    d[j].parent = s.joints[j].parent;
    d[j].alpha = pose.position[j].dot(side) > 1e-6 ? 0.45 : 1;  // its left: the far side
    if (left[j]) d[j].colour = kLeft;
    if (right[j]) d[j].colour = kRight;
    d[j].highlighted = left[j] || right[j];
  }
  return d;
}

void set_colour(cairo_t* cr, const Rgb& c, double alpha) {
  cairo_set_source_rgba(cr, c.r, c.g, c.b, alpha);
}

// Draws `d` into the box (x, y, w, h) at `scale` pixels per mm, the extent's bottom on the
// box's baseline.
void draw_skeleton(cairo_t* cr, const std::vector<Drawn>& d, const Extent& e, double scale,
                   double x, double y, double w, double h) {
  const double ox = x + w / 2 - scale * (e.x0 + e.x1) / 2;
  const double oy = y + h / 2 + scale * (e.y0 + e.y1) / 2;
  const auto px = [&](const Drawn& p) { return ox + scale * p.x; };
  const auto py = [&](const Drawn& p) { return oy - scale * p.y; };
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  for (int pass = 0; pass < 2; ++pass) {  // the far side first, so the near side covers it
    for (const Drawn& p : d) {
      if ((p.alpha < 1) != (pass == 0) || p.parent < 0 || !p.visible) continue;
      const Drawn& q = d[static_cast<std::size_t>(p.parent)];
      if (!q.visible) continue;
      set_colour(cr, p.colour, p.alpha);
      cairo_set_line_width(cr, p.highlighted ? 4.5 : 3.0);
      cairo_move_to(cr, px(q), py(q));
      cairo_line_to(cr, px(p), py(p));
      cairo_stroke(cr);
    }
  }
  for (const Drawn& p : d) {
    if (!p.visible) continue;
    set_colour(cr, p.colour, p.alpha);
    cairo_arc(cr, px(p), py(p), 2.6, 0, 2 * 3.14159265358979323846);
    cairo_fill(cr);
  }
}

double fit_scale(const Extent& e, double w, double h) {
  const double sx = w / std::max(1.0, e.x1 - e.x0), sy = h / std::max(1.0, e.y1 - e.y0);
  return std::min(sx, sy);
}

void text(cairo_t* cr, double x, double y, const std::string& s, double size, bool bold) {
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
  cairo_move_to(cr, x, y);
  cairo_show_text(cr, s.c_str());
}

}  // namespace

MotionSheet write_motion_sheet(const std::string& path, const formats::Recording& user,
                               const formats::Skeleton& character, const formats::Motion& motion,
                               const MotionSheetOptions& o) {
  if (o.columns < 1 || o.rows < 1 || o.cell_width < 80 || o.cell_height < 60 ||
      o.columns * o.cell_width > 16000 || o.rows * o.cell_height > 16000) {
    throw std::invalid_argument("a sheet of " + std::to_string(o.columns) + " x " +
                                std::to_string(o.rows) + " cells of " +
                                std::to_string(o.cell_width) + " x " +
                                std::to_string(o.cell_height) + " pixels is out of range");
  }
  if (user.joints.names != formats::kinect_v1().names) {
    throw std::invalid_argument("the user's joint set is '" + user.joints.name +
                                "'; the sheet draws Kinect v1 users");
  }
  if (user.frames.empty() || motion.frame_count() == 0) {
    throw std::invalid_argument("nothing to draw: the recording or the motion has no frames");
  }
  if (motion.joint_count != character.size()) {
    throw std::invalid_argument("the motion has " + std::to_string(motion.joint_count) +
                                " joints, the character " + std::to_string(character.size()));
  }

  MotionSheet sheet;
  const std::size_t cells =
      std::min<std::size_t>(static_cast<std::size_t>(o.columns * o.rows), motion.frame_count());
  for (std::size_t i = 0; i < cells; ++i) {
    sheet.frames.push_back(cells == 1 ? 0 : i * (motion.frame_count() - 1) / (cells - 1));
  }
  const std::vector<std::size_t> order = formats::replay_order(user, motion.fps);
  const auto user_frame = [&](std::size_t k) -> const formats::UserFrame& {
    return user.frames[order[std::min(k, order.size() - 1)]];
  };
  const std::vector<bool> left = subtree(character, o.highlight_left);
  const std::vector<bool> right = subtree(character, o.highlight_right);

  // One extent per side over every drawn cell.
  std::vector<std::vector<Drawn>> users, characters;
  Extent user_extent, character_extent;
  for (std::size_t k : sheet.frames) {
    users.push_back(draw_user(user_frame(k)));
    characters.push_back(draw_character(character, motion, k, left, right));
    for (const Drawn& p : users.back()) {
      if (p.visible) user_extent.add(p.x, p.y);
    }
    for (const Drawn& p : characters.back()) character_extent.add(p.x, p.y);
  }

  sheet.width = o.columns * o.cell_width;
  sheet.height = o.rows * o.cell_height;
  std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface(
      cairo_image_surface_create(CAIRO_FORMAT_RGB24, sheet.width, sheet.height),
      &cairo_surface_destroy);
  std::unique_ptr<cairo_t, decltype(&cairo_destroy)> context(cairo_create(surface.get()),
                                                             &cairo_destroy);
  cairo_t* cr = context.get();
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);

  const double pad = 10, label = 22;
  const double half = o.cell_width / 2.0 - 1.5 * pad, body = o.cell_height - label - 2 * pad;
  const double user_scale = fit_scale(user_extent, half, body);
  const double character_scale = fit_scale(character_extent, half, body);
  for (std::size_t i = 0; i < cells; ++i) {
    const double x = static_cast<double>(static_cast<int>(i) % o.columns * o.cell_width);
    const double y = static_cast<double>(static_cast<int>(i) / o.columns * o.cell_height);
    const std::size_t k = sheet.frames[i];
    cairo_set_source_rgb(cr, 0.97, 0.97, 0.96);
    cairo_rectangle(cr, x + 2, y + 2, o.cell_width - 4, o.cell_height - 4);
    cairo_fill(cr);
    draw_skeleton(cr, users[i], user_extent, user_scale, x + pad, y + label + pad, half, body);
    draw_skeleton(cr, characters[i], character_extent, character_scale,
                  x + o.cell_width / 2.0 + pad / 2, y + label + pad, half, body);
    char when[64];
    std::snprintf(when, sizeof when, "%.1f s  (frame %zu)", static_cast<double>(k) / motion.fps, k);
    set_colour(cr, kText, 1);
    text(cr, x + pad, y + 18, when, 13, false);
    if (k < o.classes.size() && o.classes[k] >= 0 &&
        static_cast<std::size_t>(o.classes[k]) < o.class_names.size()) {
      text(cr, x + o.cell_width / 2.0 + pad / 2, y + 18,
           o.class_names[static_cast<std::size_t>(o.classes[k])], 14, true);
    }
  }

  cairo_surface_flush(surface.get());
  formats::RgbImage image(sheet.width, sheet.height);
  const unsigned char* pixels = cairo_image_surface_get_data(surface.get());
  const int stride = cairo_image_surface_get_stride(surface.get());
  for (int py = 0; py < sheet.height; ++py) {
    const auto* row =
        reinterpret_cast<const std::uint32_t*>(pixels + static_cast<std::ptrdiff_t>(py) * stride);
    for (int px = 0; px < sheet.width; ++px) {
      std::uint8_t* out = image.rgb.data() + 3 * (static_cast<std::size_t>(py) * sheet.width + px);
      out[0] = static_cast<std::uint8_t>(row[px] >> 16);
      out[1] = static_cast<std::uint8_t>(row[px] >> 8);
      out[2] = static_cast<std::uint8_t>(row[px]);
    }
  }
  formats::write_png(path, image);
  return sheet;
}

}  // namespace puppet::trainer
