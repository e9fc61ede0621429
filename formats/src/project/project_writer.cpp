// Writes a Project as TOML in the layout of docs/formats/project.md: sections in schema
// order, defaults written out so the file documents itself, paths as written.
#include <algorithm>
#include <charconv>
#include <cstdio>
#include <sstream>

#include "core/files.h"
#include "project/project.h"

namespace puppet::formats {

namespace {

std::string toml_string(std::string_view s) {
  std::string out = "\"";
  for (char ch : s) {
    auto u = static_cast<unsigned char>(ch);
    switch (ch) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\r':
        out += "\\r";
        break;
      default:
        if (u < 0x20 || u == 0x7f) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04X", static_cast<unsigned>(u));
          out += buf;
        } else {
          out += ch;
        }
    }
  }
  return out + "\"";
}

// Shortest text that reads back as the same double, always with a '.' or an exponent so
// TOML reads it as a float.
std::string toml_float(double v) {
  char buf[64];
  auto result = std::to_chars(buf, buf + sizeof buf, v);
  std::string s(buf, result.ptr);
  if (s.find_first_of(".eE") == std::string::npos) s += ".0";
  return s;
}

std::string toml_range(const FrameRange& r) {
  return "[" + std::to_string(r.first) + ", " + std::to_string(r.last) + "]";
}

std::string toml_pairs(const std::vector<JointPair>& pairs) {
  std::string out = "[";
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    out += (i ? ", [" : "[") + toml_string(pairs[i].user) + ", " + toml_string(pairs[i].character) +
           "]";
  }
  return out + "]";
}

bool is_simple(const ClassExample& e) {
  return e.segment.empty() && !e.frames && e.subject.empty();
}

class Writer {
 public:
  void key(std::string_view k, const std::string& value) { out_ << k << " = " << value << "\n"; }
  void str(std::string_view k, std::string_view value) { key(k, toml_string(value)); }
  void num(std::string_view k, double value) { key(k, toml_float(value)); }
  void integer(std::string_view k, std::uint64_t value) { key(k, std::to_string(value)); }
  void boolean(std::string_view k, bool value) { key(k, value ? "true" : "false"); }
  void header(std::string_view h) { out_ << "\n" << h << "\n"; }
  std::string text() const { return out_.str(); }

 private:
  std::ostringstream out_;
};

}  // namespace

std::string format_project(const Project& p) {
  Writer w;
  w.str("format", "puppet-project");
  w.integer("version", Project::kVersion);
  if (!p.name.empty()) w.str("name", p.name);

  w.header("[user]");
  w.str("joint_set", p.user.skeleton ? p.user.skeleton->as_written : p.user.joint_set);
  w.boolean("mirror", p.user.mirror);
  if (p.user.scale_to_mm) w.num("scale_to_mm", *p.user.scale_to_mm);
  if (p.user.joint_map) w.str("joint_map", p.user.joint_map->as_written);

  const ProjectCharacter& c = p.character;
  w.header("[character]");
  w.str("file", c.file.as_written);
  if (c.scale_to_mm) w.num("scale_to_mm", *c.scale_to_mm);
  if (!c.exclude.empty()) {
    std::string list = "[";
    for (std::size_t i = 0; i < c.exclude.size(); ++i) {
      list += (i ? ", " : "") + toml_string(c.exclude[i]);
    }
    w.key("exclude", list + "]");
  }
  if (c.up) w.str("up", *c.up);
  if (c.forward) w.str("forward", *c.forward);
  if (c.head) w.str("head", *c.head);

  const ProjectMatching& m = p.matching;
  w.header("[matching]");
  w.str("method", m.method == MatchingMethod::Paper ? "paper" : "default");
  if (m.auto_weights) {
    w.str("weights", "auto");
  } else {
    w.key("weights", "{ ori = " + toml_float(m.w_ori) + ", bet = " + toml_float(m.w_bet) +
                         ", per = " + toml_float(m.w_per) + " }");
  }
  w.num("min_similarity", m.min_similarity);
  if (!m.pins.empty()) w.key("pins", toml_pairs(m.pins));
  if (!m.forbid.empty()) w.key("forbid", toml_pairs(m.forbid));

  const ProjectClassifier& k = p.classifier;
  w.header("[classifier]");
  w.integer("window", k.window);
  if (k.budget.kind == ClassifierBudget::Kind::VectorDims) {
    w.str("budget", "support_vectors*dims <= " + std::to_string(k.budget.limit));
  } else if (k.budget.kind == ClassifierBudget::Kind::Bytes) {
    w.integer("budget", k.budget.limit);
  } else if (k.budget.kind == ClassifierBudget::Kind::Unlimited) {
    w.str("budget", "none");
  }
  w.integer("switch_frames", k.switch_frames);
  w.num("rejection_margin", k.rejection_margin);
  w.str("kernel", k.kernel == SvmKernel::Linear ? "linear" : "rbf");
  if (k.c) w.num("C", *k.c);
  if (k.gamma) w.num("gamma", *k.gamma);
  w.str("cross_validation", k.cross_validation == CrossValidation::KFold ? "k-fold" : "by-subject");
  w.integer("folds", k.folds);
  w.str("still_ends", k.still_ends_to_idle ? "idle" : "keep");

  const ProjectRegression& r = p.regression;
  w.header("[regression]");
  std::string forms = "[";
  for (std::size_t i = 0; i < r.forms.size(); ++i)
    forms += (i ? ", " : "") + toml_string(r.forms[i]);
  w.key("forms", forms + "]");
  w.integer("folds", r.folds);
  if (!r.drivers.empty()) {
    std::string list = "[";
    for (std::size_t i = 0; i < r.drivers.size(); ++i) {
      const RegressionDriver& d = r.drivers[i];
      list += std::string(i ? ",\n  " : "\n  ") + "{ joint = " + toml_string(d.joint) +
              ", channel = " + toml_string(d.channel) + ", user = " + toml_string(d.user) + " }";
    }
    w.key("drivers", list + "\n]");
  }

  w.header("[synthesis]");
  w.integer("crossfade_frames", p.synthesis.crossfade_frames);
  w.integer("ease_frames", p.synthesis.ease_frames);

  for (const ProjectPair& pair : p.pairs) {
    w.header("[[pair]]");
    w.str("user", pair.user.as_written());
    w.str("character", pair.character.as_written());
    w.str("align", pair.align == PairAlign::Dtw ? "dtw" : "resample");
    if (pair.user_frames) w.key("user_frames", toml_range(*pair.user_frames));
    if (pair.character_frames) w.key("character_frames", toml_range(*pair.character_frames));
  }

  for (const ProjectClass& cls : p.classes) {
    w.header("[[class]]");
    w.str("name", cls.name);
    if (cls.clip) w.str("clip", cls.clip->as_written());
    w.boolean("idle", cls.idle);
    bool simple = std::all_of(cls.examples.begin(), cls.examples.end(), is_simple);
    if (simple) {
      std::string list = "[";
      for (std::size_t i = 0; i < cls.examples.size(); ++i) {
        list += (i ? ", " : "") + toml_string(cls.examples[i].file.as_written());
      }
      w.key("examples", list + "]");
      continue;
    }
    // Tables for all, so the order of the examples survives a round trip.
    for (const ClassExample& e : cls.examples) {
      w.header("[[class.example]]");
      w.str("file", e.file.as_written());
      if (!e.segment.empty()) w.str("segment", e.segment);
      if (e.frames) w.key("frames", toml_range(*e.frames));
      if (!e.subject.empty()) w.str("subject", e.subject);
    }
  }
  return w.text();
}

void write_project(const std::string& path, const Project& project) {
  write_file_atomic(path, format_project(project));
}

}  // namespace puppet::formats
