#include "export/model_contents.h"

#include <cstring>
#include <stdexcept>

#include "fit/user_angles.h"

namespace puppet::trainer {

std::uint16_t StringTable::add(const std::string& text) {
  for (std::size_t i = 0; i < strings_.size(); ++i) {
    if (strings_[i] == text) return static_cast<std::uint16_t>(i);
  }
  if (strings_.size() >= 0xFFFF) throw std::invalid_argument("more than 65535 names in a model");
  if (text.find('\0') != std::string::npos) {
    throw std::invalid_argument("a name with a NUL byte cannot be stored: " + text);
  }
  strings_.push_back(text);
  return static_cast<std::uint16_t>(strings_.size() - 1);
}

std::vector<std::uint8_t> StringTable::bytes() const {
  std::vector<std::uint8_t> out(4 * strings_.size());
  for (std::size_t i = 0; i < strings_.size(); ++i) {
    const auto at = static_cast<std::uint32_t>(out.size());
    std::memcpy(out.data() + 4 * i, &at, sizeof at);
    out.insert(out.end(), strings_[i].begin(), strings_[i].end());
    out.push_back(0);
  }
  return out;
}

// Both sides number the channels alike (docs/fit.md, models/FORMAT.md "user bones").
static_assert(kUserChannelCount == static_cast<int>(rt::kUserChannelCount),
              "the trainer's and the runtime's user channels must be the same");

std::uint16_t runtime_user_channel(int trainer_channel) {
  if (trainer_channel < 0 || trainer_channel >= kUserChannelCount) {
    throw std::invalid_argument("user channel " + std::to_string(trainer_channel) +
                                " out of range");
  }
  return static_cast<std::uint16_t>(trainer_channel);
}

ModelContents build_model_contents(const FitResult& fit, const formats::Project& project) {
  ModelContents out;
  add_character(fit, project, out);
  add_clips(fit, project, out);
  add_regression(fit, out);
  add_classifier(fit, out);
  return out;
}

}  // namespace puppet::trainer
