// A take's labelled segments as keys 0-9 mark them while `puppet-run kinect record` records:
// key 1..9 starts a segment labelled with that key's name (from --keys) on the frame it was
// taken on, ending the open one there; key 0 ends the open one (the frames after it belong to
// no key). Kept apart from the sensor and the terminal so the rules are one piece of code.
// Reference: docs/cli.md ("puppet-run kinect record").
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "model/recording.h"

namespace puppet::drivers::cli {

// At most one name per key 1 to 9.
constexpr std::size_t kMaxKeyLabels = 9;

// The labels of --keys "wave,jump" (key 1 wave, key 2 jump). Refused with
// std::invalid_argument naming --keys: no names, more than 9, an empty name (a project's
// `segment = ""` means the whole file, so it could not pick such a segment out) or one a
// recording cannot hold (the rules --label's name is held to).
std::vector<std::string> parse_key_labels(const std::string& list);

class KeySegments {
 public:
  explicit KeySegments(std::vector<std::string> labels) : labels_(std::move(labels)) {}

  // Byte `key` taken on take frame `frame` (frames count from 0, never backwards), whose
  // time is `time_s`. Returns the line to tell the performer ("segment wave from 3.20 s"),
  // "" for a byte that says nothing (a newline).
  std::string key(char key, std::size_t frame, double time_s);

  // The segments of a take of `frames` frames, in frame order: the keys' (the open one ends
  // on the last frame; one left with no frames, two keys on one frame, is dropped) and,
  // unless `fill` is empty, one labelled `fill` over each stretch no key's segment covers.
  std::vector<formats::Segment> segments(std::size_t frames, const std::string& fill) const;

  // The open segment's label, "" when none is open.
  std::string open_label() const { return open_ ? labels_[open_->label] : ""; }
  const std::vector<std::string>& labels() const { return labels_; }

 private:
  struct Open {
    std::size_t label;  // index into labels_
    std::size_t first;
  };
  void close(std::size_t before);

  std::vector<std::string> labels_;
  std::vector<formats::Segment> closed_;
  std::optional<Open> open_;
};

}  // namespace puppet::drivers::cli
