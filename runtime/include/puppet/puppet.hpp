// The C API's thin C++ face: the same calls as members, nothing more. Header-only, no
// exceptions, no allocation, no standard library: it builds wherever the runtime does.
//
//   puppet::Model model(bytes, size);                 // validates; model.status(), .info()
//   puppet::Instance character;
//   character.init(workspace, model.workspace_bytes(), model);
//   character.step(frame, &pose);
#ifndef PUPPET_PUPPET_HPP
#define PUPPET_PUPPET_HPP

#include "puppet/puppet.h"

namespace puppet {

inline const char* message(puppet_status status) {
  return puppet_status_message(status);
}

// A model's bytes and what checking them said. The bytes are not copied: they must outlive
// the Model and every Instance made from it.
class Model {
 public:
  Model(const void* bytes, size_t size) : bytes_(bytes), size_(size) {
    status_ = puppet_model_check(bytes, size, &info_);
  }
  bool ok() const { return status_ == PUPPET_OK; }
  puppet_status status() const { return status_; }
  // The summary, and on failure the message that says what is wrong.
  const puppet_model_info& info() const { return info_; }
  size_t workspace_bytes() const { return info_.workspace_bytes; }
  const void* bytes() const { return bytes_; }
  size_t size() const { return size_; }

 private:
  const void* bytes_;
  size_t size_;
  puppet_status status_;
  puppet_model_info info_;
};

// One character, living in the caller's workspace. Copying the object copies the handle,
// not the state; the workspace is the state.
class Instance {
 public:
  puppet_status init(void* workspace, size_t workspace_size, const Model& model) {
    return puppet_instance_init(workspace, workspace_size, model.bytes(), model.size(), &instance_);
  }
  puppet_status step(const puppet_user_frame& frame, puppet_character_pose* pose) {
    return puppet_step(instance_, &frame, pose);
  }
  puppet_status reset() { return puppet_reset(instance_); }
  puppet_status joint(uint32_t index, puppet_joint_info* info) const {
    return puppet_joint(instance_, index, info);
  }
  const char* class_name(uint32_t index) const { return puppet_class_name(instance_, index); }
  const char* model_name() const { return puppet_model_name(instance_); }
  puppet_status info(puppet_model_info* out) const { return puppet_instance_info(instance_, out); }

  explicit operator bool() const { return instance_ != nullptr; }
  puppet_instance* handle() { return instance_; }
  const puppet_instance* handle() const { return instance_; }

 private:
  puppet_instance* instance_ = nullptr;
};

}  // namespace puppet

#endif  // PUPPET_PUPPET_HPP
