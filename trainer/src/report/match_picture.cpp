#include "report/match_picture.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "report/html.h"
#include "report/name_placement.h"
#include "report/rig_view.h"
#include "report/svg_plot.h"

namespace puppet::trainer {

const std::vector<SimilarityBand>& similarity_bands() {
  // Similarity is 1 / cost: 1000 for identical joints, about 1.4 where the default method
  // stops making pairs (w.K = 0.7), below 1 only for the paper's method or a pin. The bands
  // are roughly logarithmic, green to red.
  static const std::vector<SimilarityBand> bands{{10, "#1b7837", "≥ 10"},
                                                 {5, "#5aae61", "5–10"},
                                                 {2, "#d6a000", "2–5"},
                                                 {1, "#e66101", "1–2"},
                                                 {0, "#b2182b", "< 1"}};
  return bands;
}

const SimilarityBand& similarity_band(double similarity) {
  for (const SimilarityBand& b : similarity_bands()) {
    if (similarity >= b.from) return b;
  }
  return similarity_bands().back();  // NaN
}

namespace {

constexpr double kNameFont = 8, kMargin = 12, kGap = 170, kDot = 3;
// How far a name may sit from its joint: sideways with a leader line, and above or below
// the band the skeletons are drawn in.
constexpr double kLeader = 12, kNameReach = 3 * (kNameFont + 1);
constexpr int kTitleFont = 13, kCaptionFont = 11;
const char* const kUnmatchedColour = "#b2182b";

std::string num(double v) {
  return fixed(v, 1);
}

enum class Mark { Candidate, Matched, Unmatched };  // Candidate: the method never considered it

// One skeleton placed in the picture: its box starts `label_room` px right of `x0`.
struct Panel {
  const MatchRig* rig = nullptr;
  RigView view;
  double scale = 1, x0 = 0, y0 = 0, label_room = 0;
  std::vector<Mark> mark;
  std::vector<std::string> colour;  // of each matched joint's pair

  Eigen::Vector2d px(std::size_t j) const {
    return {x0 + label_room + (view.at[j].x() + view.size.x() / 2) * scale,
            y0 + (view.size.y() / 2 - view.at[j].y()) * scale};
  }
  double width() const { return view.size.x() * scale + 2 * label_room; }
};

// Both skeletons get the same height; one that lies flat (a snake) is fitted by its length.
Panel make_panel(const MatchRig& rig, double height) {
  Panel p;
  p.rig = &rig;
  p.view = view_rig(rig);
  const Eigen::Vector2d size = p.view.size;
  const double tiny = 1e-6 * std::max({size.x(), size.y(), 1.0});
  double s = size.y() > tiny ? height / size.y() : std::numeric_limits<double>::infinity();
  if (size.x() > tiny) s = std::min(s, 3 * height / size.x());
  p.scale = std::isfinite(s) ? s : 1;
  for (const std::string& n : rig.graph.names) {
    p.label_room = std::max(p.label_room, text_width(n, kNameFont) + kDot + kLeader + 4);
  }
  p.mark.assign(rig.graph.size(), Mark::Candidate);
  p.colour.assign(rig.graph.size(), "");
  return p;
}

bool in_rig(const Panel& p, int joint) {
  return joint >= 0 && static_cast<std::size_t>(joint) < p.rig->graph.size();
}

// The matched pairs of the result that name joints of both rigs.
std::vector<const MatchedPair*> drawn_pairs(const Panel& user, const Panel& character,
                                            const MatchResult& r) {
  std::vector<const MatchedPair*> out;
  for (const MatchedPair& p : r.pairs) {
    if (in_rig(user, p.user) && in_rig(character, p.character)) out.push_back(&p);
  }
  // Best on top: the strongest pairs are drawn last.
  std::stable_sort(out.begin(), out.end(), [](const MatchedPair* a, const MatchedPair* b) {
    return a->similarity < b->similarity;
  });
  return out;
}

void mark_joints(Panel& user, Panel& character, const MatchResult& r) {
  for (const MatchedPair& p : r.pairs) {
    if (!in_rig(user, p.user)) continue;
    const auto u = static_cast<std::size_t>(p.user);
    if (!in_rig(character, p.character)) {
      user.mark[u] = Mark::Unmatched;
      continue;
    }
    const auto c = static_cast<std::size_t>(p.character);
    user.mark[u] = character.mark[c] = Mark::Matched;
    user.colour[u] = character.colour[c] = similarity_band(p.similarity).colour;
  }
  for (int c : r.unmatched_character) {
    if (in_rig(character, c)) character.mark[static_cast<std::size_t>(c)] = Mark::Unmatched;
  }
}

std::string pair_title(const MatchRig& user, const MatchRig& character, const MatchedPair& p) {
  return user.graph.names[static_cast<std::size_t>(p.user)] + " → " +
         character.graph.names[static_cast<std::size_t>(p.character)] + ": similarity " +
         fixed(p.similarity, 2) + " (K_ori " + fixed(p.terms.ori, 3) + ", K_bet " +
         fixed(p.terms.bet, 3) + ", K_per " + fixed(p.terms.per, 3) + ")" +
         (p.pinned ? ", pinned" : "");
}

// A curve leaving the user joint and arriving at the character joint horizontally; its
// control points lie between the two, so the curve stays between the panels' joints.
std::string connectors(const Panel& user, const Panel& character, const MatchResult& r) {
  std::string out =
      "<g class=\"pairs\" fill=\"none\" stroke-width=\"1.4\" stroke-opacity=\"0.85\">\n";
  for (const MatchedPair* p : drawn_pairs(user, character, r)) {
    const Eigen::Vector2d a = user.px(static_cast<std::size_t>(p->user));
    const Eigen::Vector2d b = character.px(static_cast<std::size_t>(p->character));
    const double pull = 0.45 * (b.x() - a.x());
    out += "<path d=\"M " + num(a.x()) + " " + num(a.y()) + " C " + num(a.x() + pull) + " " +
           num(a.y()) + ", " + num(b.x() - pull) + " " + num(b.y()) + ", " + num(b.x()) + " " +
           num(b.y()) + "\" stroke=\"" + similarity_band(p->similarity).colour + "\"" +
           (p->pinned ? " stroke-dasharray=\"5 3\"" : "") + "><title>" +
           html_escape(pair_title(*user.rig, *character.rig, *p)) + "</title></path>\n";
  }
  return out + "</g>\n";
}

std::string bones(const Panel& p) {
  const RigGraph& g = p.rig->graph;
  std::string out = "<g class=\"bones\" stroke-width=\"2\" stroke-linecap=\"round\">\n";
  // The far side first, so the near side is drawn over it.
  for (bool far : {true, false}) {
    for (std::size_t j = 0; j < g.size(); ++j) {
      if (g.parent[j] < 0 || p.view.far[j] != far) continue;
      const Eigen::Vector2d a = p.px(static_cast<std::size_t>(g.parent[j])), b = p.px(j);
      out += "<line x1=\"" + num(a.x()) + "\" y1=\"" + num(a.y()) + "\" x2=\"" + num(b.x()) +
             "\" y2=\"" + num(b.y()) + "\" stroke=\"" + (far ? "#c4c4c4" : "#555") + "\"/>\n";
    }
  }
  return out + "</g>\n";
}

std::string dot(const Eigen::Vector2d& at, Mark mark, const std::string& colour,
                const std::string& title) {
  const std::string where = "<circle cx=\"" + num(at.x()) + "\" cy=\"" + num(at.y()) + "\" r=\"";
  std::string attrs;
  switch (mark) {
    case Mark::Matched:
      attrs = num(kDot) + "\" fill=\"" + colour + "\" stroke=\"#fff\" stroke-width=\"0.6\"";
      break;
    case Mark::Unmatched:
      attrs = num(kDot + 0.5) + "\" fill=\"#fff\" stroke=\"" + kUnmatchedColour +
              "\" stroke-width=\"1.5\"";
      break;
    case Mark::Candidate:
      attrs = num(kDot / 2) + "\" fill=\"#999\"";
      break;
  }
  if (title.empty()) return where + attrs + "/>";
  return where + attrs + "><title>" + html_escape(title) + "</title></circle>\n";
}

std::string joints(const Panel& p) {
  const RigGraph& g = p.rig->graph;
  std::string out = "<g class=\"joints\">\n";
  for (std::size_t j = 0; j < g.size(); ++j) {
    const char* what = p.mark[j] == Mark::Matched     ? ""
                       : p.mark[j] == Mark::Unmatched ? ": unmatched"
                                                      : ": not a candidate";
    out += dot(p.px(j), p.mark[j], p.colour[j], g.names[j] + what);
  }
  return out + "</g>\n";
}

// The names in the places name_placement.h finds, a leader line to those pushed away.
std::string names(const Panel& p, double top, double bottom) {
  const RigGraph& g = p.rig->graph;
  std::vector<Eigen::Vector2d> at;
  for (std::size_t j = 0; j < g.size(); ++j) at.push_back(p.px(j));
  NameStyle style;
  style.font = kNameFont;
  style.dot = kDot;
  style.leader = kLeader;
  const std::vector<NamePlace> places =
      place_names(at, g.names, p.x0 + p.width() / 2, top, bottom, style);
  // A white halo under each name keeps it legible where a curve or a bone runs beneath.
  std::string out = "<g class=\"names\" font-size=\"" + num(kNameFont) +
                    "\" stroke=\"#fff\" stroke-width=\"2.5\" stroke-opacity=\"0.8\" "
                    "paint-order=\"stroke\">\n";
  for (std::size_t j = 0; j < places.size(); ++j) {
    const NamePlace& n = places[j];
    if (n.leader) {
      out += "<line x1=\"" + num(at[j].x()) + "\" y1=\"" + num(at[j].y()) + "\" x2=\"" +
             num(n.x + (n.end ? 1 : -1)) + "\" y2=\"" + num(n.y - 3) +
             "\" stroke=\"#aaa\" stroke-width=\"0.5\"/>\n";
    }
    out += "<text x=\"" + num(n.x) + "\" y=\"" + num(n.y) + "\"" +
           (n.end ? " text-anchor=\"end\"" : "") + " fill=\"" +
           (p.mark[j] == Mark::Candidate ? "#999" : "#222") + "\">" + html_escape(g.names[j]) +
           "</text>\n";
  }
  return out + "</g>\n";
}

// A row of legend entries: a sample drawn at (x, y) by `sample`, then its label.
struct Legend {
  double x, y;
  std::string svg;

  void entry(const std::string& sample, const std::string& label) {
    svg += sample + "<text x=\"" + num(x + 24) + "\" y=\"" + num(y + 3.5) + "\">" +
           html_escape(label) + "</text>\n";
    x += 24 + text_width(label, kCaptionFont) + 14;
  }
  std::string line(const std::string& stroke, const std::string& extra = "") const {
    return "<line x1=\"" + num(x) + "\" y1=\"" + num(y) + "\" x2=\"" + num(x + 18) + "\" y2=\"" +
           num(y) + "\" stroke=\"" + stroke + "\" stroke-width=\"2\"" + extra + "/>";
  }
  std::string circle(Mark mark) const {
    return dot({x + 9, y}, mark, similarity_bands().front().colour, "");
  }
};

std::vector<Legend> legend_rows(double y) {
  Legend bands{kMargin, y, ""};
  bands.svg += "<text x=\"" + num(bands.x) + "\" y=\"" + num(y + 3.5) + "\">similarity</text>\n";
  bands.x += text_width("similarity", kCaptionFont) + 8;
  for (const SimilarityBand& b : similarity_bands()) bands.entry(bands.line(b.colour), b.label);
  bands.entry(bands.line("#555", " stroke-dasharray=\"5 3\""), "pinned");
  Legend marks{kMargin, y + 18, ""};
  marks.entry(marks.circle(Mark::Matched), "matched (the colour of its pair)");
  marks.entry(marks.circle(Mark::Unmatched), "unmatched");
  marks.entry(marks.circle(Mark::Candidate), "not a candidate (end site, zero-length bone)");
  marks.entry(marks.line("#c4c4c4"), "far side");
  return {bands, marks};
}

std::string view_caption(const char* who, const Panel& p) {
  const std::string turn =
      p.view.turn_degrees != 0 ? ", turned " + fixed(p.view.turn_degrees, 0) + "°" : "";
  return std::string(who) + ": " + view_kind_name(p.view.kind) + " view" + turn + "; " +
         p.rig->pose;
}

std::vector<std::string> captions(const Panel& user, const Panel& character, const MatchResult& r) {
  int matched = 0;
  for (const MatchedPair& p : r.pairs) matched += p.character >= 0;
  std::vector<std::string> lines{
      std::string(match_method_name(r.method)) + " method, weights " + fixed(r.weights.ori, 2) +
          ", " + fixed(r.weights.bet, 2) + ", " + fixed(r.weights.per, 2) + "; " +
          std::to_string(matched) + " of " + std::to_string(r.pairs.size()) +
          " user joints matched, " + std::to_string(r.unmatched_character.size()) +
          " character joints unmatched",
      view_caption("user", user), view_caption("character", character)};
  if (!character.rig->helpers.empty()) {
    std::string h = "character helper bones left out:";
    for (const std::string& n : character.rig->helpers) h += " " + n;
    lines.push_back(h);
  }
  return lines;
}

}  // namespace

std::string match_picture_svg(const MatchRig& user, const MatchRig& character,
                              const MatchResult& result, const MatchPictureOptions& options) {
  const double height = std::max(options.skeleton_height, 40.0);
  Panel u = make_panel(user, height), c = make_panel(character, height);
  mark_joints(u, c, result);
  const std::vector<std::string> lines = captions(u, c, result);

  // Vertical layout: title, captions, the skeletons (centred in a band of `height`), legend.
  double y = kMargin;
  const bool titled = !options.title.empty();
  if (titled) y += kTitleFont;
  const double first_caption = y + kCaptionFont + 4;
  y = first_caption + static_cast<double>(lines.size() - 1) * (kCaptionFont + 4) + 4 + kNameReach;
  const double band_top = y, band_bottom = band_top + height;
  const double legend_y = band_bottom + kNameReach + 14;
  const double total_h = std::ceil(legend_y + 18 + kMargin);
  std::vector<Legend> legend = legend_rows(legend_y);

  // Horizontal: the panels side by side, centred when the text is the wider part.
  const double panels = u.width() + kGap + c.width();
  double width = panels;
  if (titled) width = std::max(width, text_width(options.title, kTitleFont));
  for (const std::string& l : lines) width = std::max(width, text_width(l, kCaptionFont));
  for (const Legend& l : legend) width = std::max(width, l.x - kMargin);
  const double total_w = std::ceil(width + 2 * kMargin);
  u.x0 = (total_w - panels) / 2;
  c.x0 = u.x0 + u.width() + kGap;
  u.y0 = band_top + (height - u.view.size.y() * u.scale) / 2;
  c.y0 = band_top + (height - c.view.size.y() * c.scale) / 2;

  std::string svg = svg_open(total_w, total_h);
  svg += "<title>joint match: " + html_escape(titled ? options.title : lines.front()) +
         "</title>\n<rect width=\"" + num(total_w) + "\" height=\"" + num(total_h) +
         "\" fill=\"#fff\"/>\n";
  if (titled) {
    svg += "<text x=\"" + num(kMargin) + "\" y=\"" + num(kMargin + kTitleFont - 2) +
           "\" font-size=\"" + std::to_string(kTitleFont) + "\" font-weight=\"bold\">" +
           html_escape(options.title) + "</text>\n";
  }
  svg +=
      "<g class=\"captions\" font-size=\"" + std::to_string(kCaptionFont) + "\" fill=\"#444\">\n";
  for (std::size_t i = 0; i < lines.size(); ++i) {
    svg += "<text x=\"" + num(kMargin) + "\" y=\"" +
           num(first_caption + static_cast<double>(i) * (kCaptionFont + 4)) + "\">" +
           html_escape(lines[i]) + "</text>\n";
  }
  svg += "</g>\n" + connectors(u, c, result);
  for (const Panel* p : {&u, &c}) {
    svg += std::string("<g class=\"") + (p == &u ? "user" : "character") + "\">\n" + bones(*p) +
           joints(*p) + names(*p, band_top - kNameReach, band_bottom + kNameReach) + "</g>\n";
  }
  svg += "<g class=\"legend\" font-size=\"" + std::to_string(kCaptionFont) + "\">\n";
  for (const Legend& l : legend) svg += l.svg;
  return svg + "</g>\n</svg>\n";
}

}  // namespace puppet::trainer
