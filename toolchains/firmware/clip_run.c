#include "clip_run.h"

#include <string.h>

#include "fingerprint.h"

static int32_t read_i32(const uint8_t* p) {
  return (int32_t)((uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 |
                   (uint32_t)p[3] << 24);
}

/* A clip record into the runtime's frame, field by field (the record's byte order is
 * little-endian on every target). */
static void read_frame(const uint8_t* record, puppet_user_frame* frame) {
  for (int j = 0; j < PUPPET_USER_JOINTS; ++j) {
    for (int c = 0; c < 3; ++c) frame->position_mm[j][c] = read_i32(record + 12 * j + 4 * c);
  }
  memcpy(frame->tracking, record + 240, PUPPET_USER_JOINTS);
  frame->user_present = record[260];
  memset(frame->reserved, 0, sizeof frame->reserved);
}

clip_run_result clip_run(const void* model, size_t model_size, const uint8_t* frames,
                         uint32_t frame_count, void* workspace, size_t workspace_size,
                         int32_t* rotations, uint32_t joint_capacity, int32_t perturb_frame) {
  clip_run_result result = {PUPPET_OK, 0, 0, 0, PUPPET_FNV_OFFSET};
  puppet_instance* instance = NULL;
  result.status = puppet_instance_init(workspace, workspace_size, model, model_size, &instance);
  if (result.status != PUPPET_OK) return result;
  puppet_model_info info;
  result.status = puppet_instance_info(instance, &info);
  if (result.status != PUPPET_OK) return result;
  result.joints = info.character_joints;
  result.workspace = info.workspace_bytes;
  if (info.character_joints > joint_capacity) {
    result.status = PUPPET_ERROR_BAD_ARGUMENT;
    return result;
  }

  puppet_character_pose pose;
  memset(&pose, 0, sizeof pose);
  pose.rotations_q30 = rotations;
  pose.joint_capacity = joint_capacity;
  for (uint32_t f = 0; f < frame_count; ++f) {
    puppet_user_frame frame;
    read_frame(frames + (size_t)f * PUPPET_CLIP_FRAME_BYTES, &frame);
    result.status = puppet_step(instance, &frame, &pose);
    if (result.status != PUPPET_OK) return result;
    if ((int32_t)f == perturb_frame) rotations[0] ^= 1;
    for (uint32_t i = 0; i < 4 * info.character_joints; ++i) {
      result.hash = fnv1a_i32(result.hash, rotations[i]);
    }
    for (int c = 0; c < 3; ++c) result.hash = fnv1a_i32(result.hash, pose.root_translation_mm[c]);
    result.hash = fnv1a_i32(result.hash, pose.class_index);
    result.hash = fnv1a_i32(result.hash, pose.user_weight_q15);
    result.frames = f + 1;
  }
  return result;
}

void clip_hash_hex(uint64_t hash, char out[17]) {
  static const char kDigits[] = "0123456789abcdef";
  for (int i = 0; i < 16; ++i) out[i] = kDigits[(hash >> (60 - 4 * i)) & 0xF];
  out[16] = '\0';
}
