// The match picture on the real characters in ../shared/data: Kinect v1 against the Husky
// (without pins, and with the pins of the Husky project: elbows to the ears) and the Fox.
// Each picture is written to the build tree for a person to look at, and its size printed.
#include <catch2/catch.hpp>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>

#include "core/files.h"
#include "match_fixtures.h"
#include "report/match_picture.h"
#include "report/rig_view.h"
#include "svg_structure.h"
#include "test_paths.h"

using namespace puppet;

namespace {

struct Drawn {
  std::string svg;
  test::XmlElement root;
  std::set<std::string> curves;  // "User → Character" of each curve
  std::set<std::string> dashed;
  std::map<std::string, double> character_x;  // joint dots of the character, by name
};

Drawn draw(const std::string& name, const trainer::MatchRig& user,
           const trainer::MatchRig& character, const trainer::MatchResult& result) {
  test::print_match(name, user, character, result);
  trainer::MatchPictureOptions o;
  o.title = "kinect-v1 → " + name;
  Drawn d;
  d.svg = trainer::match_picture_svg(user, character, result, o);
  static const std::string dir = test::scratch_dir("match-picture");  // emptied once
  const std::string file = dir + "/" + name + ".svg";
  formats::write_file_atomic(file, d.svg);
  d.root = test::parse_xml(d.svg);
  std::printf("picture %s: %s x %s px, %zu bytes (%s)\n", name.c_str(),
              d.root.attr("width").c_str(), d.root.attr("height").c_str(), d.svg.size(),
              file.c_str());
  for (const test::XmlElement* p : d.root.group("pairs")->all("path")) {
    const std::string t = p->all("title").at(0)->text;
    const std::string key = t.substr(0, t.find(':'));
    d.curves.insert(key);
    if (!p->attr("stroke-dasharray").empty()) d.dashed.insert(key);
  }
  for (const test::XmlElement* c : d.root.group("character")->all("circle")) {
    const std::string t = c->all("title").at(0)->text;
    d.character_x[t.substr(0, t.find(':'))] = std::stod(c->attr("cx"));
  }
  // Every point inside the viewBox.
  std::istringstream box_text(d.root.attr("viewBox"));
  double x0 = 0, y0 = 0, w = 0, h = 0;
  box_text >> x0 >> y0 >> w >> h;
  REQUIRE(w > 0);
  for (const test::SvgPoint& p : test::svg_points(d.root)) {
    INFO(p.where);
    CHECK((p.x >= x0 && p.x <= x0 + w && p.y >= y0 && p.y <= y0 + h));
  }
  return d;
}

std::set<std::string> expected_curves(const trainer::MatchRig& u, const trainer::MatchRig& c,
                                      const trainer::MatchResult& r) {
  std::set<std::string> out;
  for (const auto& p : r.pairs) {
    if (p.character >= 0) {
      out.insert(u.graph.names[static_cast<std::size_t>(p.user)] + " → " +
                 c.graph.names[static_cast<std::size_t>(p.character)]);
    }
  }
  return out;
}

}  // namespace

TEST_CASE("Kinect v1 -> Husky, drawn without and with the project's pins") {
  const auto user = test::kinect_user(formats::kinect_v1());
  const auto husky = test::character_rig(test::shared_data("characters/glb/Husky.glb"));
  CHECK(trainer::view_rig(user).kind == trainer::ViewKind::Front);
  CHECK(trainer::view_rig(husky).kind == trainer::ViewKind::LeftSide);

  const auto plain = test::run_match(user, husky);
  const Drawn d = draw("Husky", user, husky, plain);
  CHECK(d.curves == expected_curves(user, husky, plain));
  CHECK(d.dashed.empty());
  CHECK(d.curves.count("Head → Head") == 1);
  // Helper bones are not drawn at all; the caption says they were left out.
  std::set<std::string> texts;
  for (const test::XmlElement* t : d.root.all("text")) texts.insert(t->text);
  CHECK(texts.count("PoleTarget.L") == 0);
  CHECK(texts.count("Tail6") == 1);
  CHECK(d.svg.find("helper bones left out: ") != std::string::npos);
  // Seen from its left side, the head end faces the user's skeleton, the tail away from it.
  CHECK(d.character_x.at("Head") < d.character_x.at("Tail6"));

  trainer::MatchOptions pinned;
  pinned.pins = {{"ElbowLeft", "Ear1.L"}, {"ElbowRight", "Ear1.R"}};
  const auto ears = trainer::match_rigs(user, husky, pinned);
  const Drawn e = draw("Husky-pinned", user, husky, ears);
  CHECK(e.curves == expected_curves(user, husky, ears));
  CHECK(e.dashed == std::set<std::string>{"ElbowLeft → Ear1.L", "ElbowRight → Ear1.R"});
  // The pins take the whole arm: the hands go up the ears too.
  const std::string hand = trainer::matched_to(user, husky, ears, "HandLeft");
  CHECK(hand.rfind("Ear", 0) == 0);
}

TEST_CASE("Kinect v1 -> Fox, drawn") {
  const auto user = test::kinect_user(formats::kinect_v1());
  const auto fox = test::character_rig(test::shared_data("characters/glb/Fox.glb"));
  CHECK(trainer::view_rig(fox).kind == trainer::ViewKind::LeftSide);
  const auto result = test::run_match(user, fox);
  const Drawn d = draw("Fox", user, fox, result);
  CHECK(d.curves == expected_curves(user, fox, result));
  CHECK(d.curves.count("HipCenter → b_Hip_01") == 1);
  // The wrists stay unmatched (docs/matching.md): rings, and no curve from them.
  const auto user_rings = d.root.group("user")->all("circle");
  std::set<std::string> unmatched;
  for (const test::XmlElement* c : user_rings) {
    const std::string t = c->all("title").at(0)->text;
    if (c->attr("fill") == "#fff") unmatched.insert(t.substr(0, t.find(':')));
  }
  CHECK(unmatched == std::set<std::string>{"WristLeft", "WristRight"});
  for (const std::string& c : d.curves) CHECK(c.rfind("Wrist", 0) != 0);
  CHECK(d.character_x.at("b_Head_05") < d.character_x.at("b_Tail03_014"));
}
