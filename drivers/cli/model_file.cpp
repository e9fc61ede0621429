#include "model_file.h"

#include <cstring>
#include <stdexcept>

#include "core/files.h"

namespace puppet::drivers::cli {

ModelFile::ModelFile(const std::string& path) : path_(path) {
  const std::string bytes = formats::read_file(path);
  size_ = bytes.size();
  words_.assign((size_ + 7) / 8, 0);
  if (size_) std::memcpy(words_.data(), bytes.data(), size_);
  status_ = puppet_model_check(words_.data(), size_, &info_);
}

void ModelFile::require_valid() const {
  if (status_ != PUPPET_OK) throw std::runtime_error(path_ + ": " + info_.message);
}

Character::Character(const ModelFile& model) {
  model.require_valid();
  workspace_.assign((model.info().workspace_bytes + 7) / 8, 0);
  const puppet_status status = puppet_instance_init(workspace_.data(), model.info().workspace_bytes,
                                                    model.data(), model.size(), &instance_);
  if (status != PUPPET_OK) {
    throw std::runtime_error(model.path() + ": " + puppet_status_message(status));
  }
  joints_ = model.info().character_joints;
}

}  // namespace puppet::drivers::cli
