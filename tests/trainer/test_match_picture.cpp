// The match picture (report/match_picture.h) on rigs the tests build: it reads back as XML,
// draws one curve per matched pair and none for an unmatched joint, marks the unmatched,
// keeps every point inside its viewBox, escapes names, and looks at a human from the front
// and at a quadruped from its side, both at the same height.
#include <algorithm>
#include <catch2/catch.hpp>
#include <map>
#include <set>
#include <sstream>

#include "match_fixtures.h"
#include "report/match_picture.h"
#include "report/rig_view.h"
#include "svg_structure.h"
#include "synthetic_rigs.h"

using namespace puppet;

namespace {

trainer::MatchRig rig_of(const std::vector<test::RigPoint>& points) {
  return trainer::prepare_user_skeleton(test::rig_from_points("synthetic", points));
}

struct Drawn {
  std::string svg;
  test::XmlElement root;
};

Drawn draw(const trainer::MatchRig& user, const trainer::MatchRig& character,
           const trainer::MatchResult& result, const std::string& title = "") {
  trainer::MatchPictureOptions o;
  o.title = title;
  Drawn d{trainer::match_picture_svg(user, character, result, o), {}};
  d.root = test::parse_xml(d.svg);
  return d;
}

std::string pair_key(const trainer::MatchRig& u, const trainer::MatchRig& c,
                     const trainer::MatchedPair& p) {
  return u.graph.names[static_cast<std::size_t>(p.user)] + " → " +
         c.graph.names[static_cast<std::size_t>(p.character)];
}

// The curve's title up to its ':' (the pair's names).
std::string title_key(const test::XmlElement& path) {
  const auto titles = path.all("title");
  REQUIRE(titles.size() == 1);
  return titles[0]->text.substr(0, titles[0]->text.find(':'));
}

std::vector<double> view_box(const test::XmlElement& root) {
  std::vector<double> v;
  std::istringstream in(root.attr("viewBox"));
  for (double x; in >> x;) v.push_back(x);
  return v;
}

void require_inside(const Drawn& d) {
  const std::vector<double> box = view_box(d.root);
  REQUIRE(box.size() == 4);
  const auto points = test::svg_points(d.root);
  REQUIRE(points.size() > 10);
  for (const test::SvgPoint& p : points) {
    INFO(p.where << " at " << p.x << ", " << p.y);
    CHECK(p.x >= box[0]);
    CHECK(p.y >= box[1]);
    CHECK(p.x <= box[0] + box[2]);
    CHECK(p.y <= box[1] + box[3]);
  }
  // Names run away from their anchor; at half an em per glyph (below any sans-serif's
  // average) they must still end inside.
  for (const test::XmlElement* t : d.root.all("text")) {
    const double x = std::stod(t->attr("x")), w = 0.5 * 8 * static_cast<double>(t->text.size());
    INFO(t->text);
    if (t->attr("text-anchor") == "end") {
      CHECK(x - w >= box[0]);
    } else {
      CHECK(x + w <= box[0] + box[2]);
    }
  }
}

// Circles of one skeleton's group, by the joint name their title starts with.
std::map<std::string, const test::XmlElement*> joint_dots(const Drawn& d, const std::string& who) {
  const test::XmlElement* g = d.root.group(who);
  REQUIRE(g != nullptr);
  std::map<std::string, const test::XmlElement*> out;
  for (const test::XmlElement* c : g->all("circle")) {
    const auto titles = c->all("title");
    REQUIRE(titles.size() == 1);
    out[titles[0]->text.substr(0, titles[0]->text.find(':'))] = c;
  }
  return out;
}

double dot_height(const Drawn& d, const std::string& who) {
  double lo = 1e9, hi = -1e9;
  for (const auto& [name, c] : joint_dots(d, who)) {
    lo = std::min(lo, std::stod(c->attr("cy")));
    hi = std::max(hi, std::stod(c->attr("cy")));
  }
  return hi - lo;
}

double dot_x(const Drawn& d, const std::string& who, const std::string& joint) {
  const auto dots = joint_dots(d, who);
  REQUIRE(dots.count(joint) == 1);
  return std::stod(dots.at(joint)->attr("cx"));
}

}  // namespace

TEST_CASE("the picture is one well-formed svg element with a viewBox of its size, no script") {
  const auto user = test::kinect_user(formats::kinect_v1());
  const auto character = rig_of(test::quadruped(420).points);
  const Drawn d = draw(user, character, test::run_match(user, character), "kinect-v1 -> rabbit");
  CHECK(d.root.name == "svg");
  CHECK(d.root.attr("xmlns") == "http://www.w3.org/2000/svg");
  const std::vector<double> box = view_box(d.root);
  REQUIRE(box.size() == 4);
  CHECK(box[0] == 0);
  CHECK(box[1] == 0);
  CHECK(box[2] == std::stod(d.root.attr("width")));
  CHECK(box[3] == std::stod(d.root.attr("height")));
  CHECK(box[2] > 400);
  CHECK(box[3] > 360);  // the skeletons' own height, by default
  CHECK(d.svg.find("<script") == std::string::npos);
  CHECK(d.svg.find("href") == std::string::npos);  // nothing outside the file
  for (const char* g : {"pairs", "user", "character", "legend"}) CHECK(d.root.group(g) != nullptr);
  // A truncated or mis-nested copy is refused by the same reader.
  CHECK_THROWS(test::parse_xml(d.svg.substr(0, d.svg.size() / 2)));
  std::string swapped = d.svg;
  swapped.replace(swapped.rfind("</g>"), 4, "</x>");
  CHECK_THROWS(test::parse_xml(swapped));
}

TEST_CASE("one curve per matched pair, coloured by its similarity; none for an unmatched joint") {
  const auto user = test::kinect_user(formats::kinect_v1());
  const auto character = rig_of(test::quadruped(0).points);
  trainer::MatchOptions o;
  o.min_similarity = 8;  // leaves the hips unmatched, the shoulders (8.7) just above
  const auto result = trainer::match_rigs(user, character, o);
  test::print_match("quadruped, minimum similarity 8", user, character, result);
  const Drawn d = draw(user, character, result);

  std::map<std::string, const trainer::MatchedPair*> expected;
  std::set<std::string> unmatched_user;
  for (const auto& p : result.pairs) {
    if (p.character >= 0) {
      expected[pair_key(user, character, p)] = &p;
    } else {
      unmatched_user.insert(user.graph.names[static_cast<std::size_t>(p.user)]);
    }
  }
  REQUIRE(expected.size() >= 3);
  REQUIRE_FALSE(unmatched_user.empty());
  REQUIRE_FALSE(result.unmatched_character.empty());

  const auto paths = d.root.group("pairs")->all("path");
  CHECK(paths.size() == expected.size());
  CHECK(d.root.all("path").size() == expected.size());  // no curve elsewhere
  std::set<std::string> drawn, colours;
  for (const test::XmlElement* path : paths) {
    const std::string key = title_key(*path);
    INFO(key);
    REQUIRE(expected.count(key) == 1);
    CHECK(drawn.insert(key).second);
    CHECK(path->attr("stroke") == trainer::similarity_band(expected[key]->similarity).colour);
    colours.insert(path->attr("stroke"));
    CHECK(path->attr("stroke-dasharray").empty());  // nothing was pinned
    const std::string from = key.substr(0, key.find(' '));
    CHECK(unmatched_user.count(from) == 0);
  }
  CHECK(colours.size() >= 2);

  // Unmatched joints are hollow rings, distinct from every matched dot.
  const auto user_dots = joint_dots(d, "user"), character_dots = joint_dots(d, "character");
  CHECK(user_dots.size() == user.graph.size());
  CHECK(character_dots.size() == character.graph.size());
  std::set<std::string> matched_fills;
  for (const auto& [key, p] : expected) {
    matched_fills.insert(
        user_dots.at(user.graph.names[static_cast<std::size_t>(p->user)])->attr("fill"));
  }
  auto check_ring = [&](const test::XmlElement* c) {
    CHECK(c->attr("fill") == "#fff");
    CHECK(matched_fills.count(c->attr("fill")) == 0);
    CHECK_FALSE(c->attr("stroke").empty());
    CHECK_THAT(c->all("title")[0]->text, Catch::EndsWith(": unmatched"));
  };
  for (const std::string& u : unmatched_user) check_ring(user_dots.at(u));
  for (int c : result.unmatched_character) {
    check_ring(character_dots.at(character.graph.names[static_cast<std::size_t>(c)]));
  }
  std::size_t rings = 0;
  for (const auto* dots : {&user_dots, &character_dots}) {
    for (const auto& [name, c] : *dots) rings += c->attr("fill") == "#fff";
  }
  CHECK(rings == unmatched_user.size() + result.unmatched_character.size());
}

TEST_CASE("pinned pairs are dashed, and the legend names every band") {
  const auto user = test::kinect_user(formats::kinect_v1());
  const auto character = rig_of(test::quadruped(420).points);
  trainer::MatchOptions o;
  o.pins = {{"ElbowLeft", "eaa0"}, {"ElbowRight", "eab0"}};
  const auto result = trainer::match_rigs(user, character, o);
  const Drawn d = draw(user, character, result);
  std::set<std::string> dashed;
  for (const test::XmlElement* path : d.root.group("pairs")->all("path")) {
    if (!path->attr("stroke-dasharray").empty()) dashed.insert(title_key(*path));
  }
  CHECK(dashed == std::set<std::string>{"ElbowLeft → eaa0", "ElbowRight → eab0"});
  std::set<std::string> legend;
  for (const test::XmlElement* t : d.root.group("legend")->all("text")) legend.insert(t->text);
  for (const auto& b : trainer::similarity_bands()) CHECK(legend.count(b.label) == 1);
  CHECK(legend.count("pinned") == 1);
  CHECK(legend.count("unmatched") == 1);
}

TEST_CASE("every point of the picture lies inside its viewBox, on any rig") {
  const auto kinect = test::kinect_user(formats::kinect_v1());
  const auto kinect2 = test::kinect_user(formats::kinect_v2());
  const std::vector<std::pair<const char*, std::vector<test::RigPoint>>> rigs{
      {"quadruped", test::quadruped(0).points},
      {"rabbit facing -X in metres", test::turned(test::quadruped(420).points, -90, 0.001)},
      {"hexapod", test::turned(test::hexapod().points, 30)},
      {"snake", test::snake(12).points},
      {"T-pose human", test::t_pose_human().points},
      {"one joint", {{"a", "", {0, 0, 0}}}},
      {"a chain", {{"a", "", {0, 0, 0}}, {"b", "a", {0, 100, 0}}, {"c", "b", {0, 200, 0}}}},
      {"zero-length bones", {{"a", "", {0, 0, 0}}, {"b", "a", {0, 0, 0}}, {"c", "a", {0, 0, 0}}}}};
  for (const auto& [name, points] : rigs) {
    const auto character = rig_of(points);
    for (const auto* user : {&kinect, &kinect2}) {
      for (auto method : {trainer::MatchMethod::Default, trainer::MatchMethod::Paper}) {
        INFO(name << ", " << trainer::match_method_name(method) << " method");
        const auto result = test::run_match(*user, character, method);
        const Drawn d = draw(*user, character, result, name);
        require_inside(d);
        int matched = 0;
        for (const auto& p : result.pairs) matched += p.character >= 0;
        CHECK(d.root.group("pairs")->all("path").size() == static_cast<std::size_t>(matched));
      }
    }
  }
}

TEST_CASE("names are escaped, and read back as they were") {
  std::vector<test::RigPoint> points = test::quadruped(0).points;
  auto odd = [](const std::string& n) { return n.empty() ? n : "<" + n + "> & \"" + n + "\""; };
  for (auto& p : points) p.name = odd(p.name), p.parent = odd(p.parent);
  const auto user = test::kinect_user(formats::kinect_v1());
  const auto character = rig_of(points);
  const auto result = test::run_match(user, character);
  const Drawn d = draw(user, character, result, "a <title> & \"quotes\"");
  CHECK(d.svg.find("<j0>") == std::string::npos);
  CHECK(d.svg.find("\"j0\"") == std::string::npos);
  std::set<std::string> texts;
  for (const test::XmlElement* t : d.root.all("text")) texts.insert(t->text);
  for (const auto& p : points) CHECK(texts.count(p.name) == 1);
  CHECK(texts.count("a <title> & \"quotes\"") == 1);
  const std::string head = "Head → " + odd("h0");
  bool head_pair = false;
  for (const test::XmlElement* path : d.root.group("pairs")->all("path")) {
    head_pair = head_pair || title_key(*path) == head;
  }
  CHECK(head_pair);
}

TEST_CASE("a human is seen from the front, a quadruped from its left side, at the same height") {
  const auto user = test::kinect_user(formats::kinect_v1());
  CHECK(trainer::view_rig(user).kind == trainer::ViewKind::Front);
  CHECK(trainer::view_rig(rig_of(test::t_pose_human().points)).kind == trainer::ViewKind::Front);
  for (double heading : {0.0, 90.0, 180.0}) {
    const auto character = rig_of(test::turned(test::quadruped(0).points, heading));
    INFO("quadruped turned " << heading);
    const trainer::RigView view = trainer::view_rig(character);
    CHECK(view.kind == trainer::ViewKind::LeftSide);
    const Drawn d = draw(user, character, test::run_match(user, character));
    // Front view: the user's left on the viewer's right. Side view: head to the left, the
    // far (right) legs drawn fainter and shifted apart from the near ones by the turn.
    CHECK(dot_x(d, "user", "HandLeft") > dot_x(d, "user", "HandRight"));
    CHECK(dot_x(d, "character", "h0") < dot_x(d, "character", "t2"));
    CHECK(std::abs(dot_x(d, "character", "hla3") - dot_x(d, "character", "hlb3")) > 5);
    const int far_leg = character.graph.find("hlb1");
    CHECK(view.far[static_cast<std::size_t>(far_leg)]);
    CHECK_FALSE(view.far[static_cast<std::size_t>(character.graph.find("hla1"))]);
    CHECK(dot_height(d, "user") == Approx(360).margin(0.2));
    CHECK(dot_height(d, "character") == Approx(360).margin(0.2));
  }
  CHECK(trainer::view_rig(rig_of(test::snake(12).points)).kind == trainer::ViewKind::LeftSide);
  CHECK(trainer::view_rig(rig_of(test::hexapod().points)).kind == trainer::ViewKind::LeftSide);
}
