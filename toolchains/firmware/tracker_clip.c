#include "tracker_clip.h"

#include <string.h>

#include "fingerprint.h"

static uint16_t read_u16(const uint8_t* p) {
  return (uint16_t)(p[0] | p[1] << 8);
}
static uint32_t read_u32(const uint8_t* p) {
  return (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 | (uint32_t)p[3] << 24;
}

int tracker_clip_read_header(const uint8_t* bytes, size_t size, tracker_clip_header* h) {
  if (size < PUPPET_DEPTH_CLIP_HEADER_BYTES || memcmp(bytes, "PUPDCLIP", 8) != 0) return -1;
  h->width = read_u16(bytes + 8);
  h->height = read_u16(bytes + 10);
  h->format = bytes[12];
  h->flags = bytes[13];
  h->frames = read_u32(bytes + 16);
  if (read_u16(bytes + 14) != 0 || h->width == 0 || h->height == 0) return -1;
  const uint64_t frame_bytes = 2ull * h->width * h->height;
  if ((size - PUPPET_DEPTH_CLIP_HEADER_BYTES) != frame_bytes * h->frames) return -1;
  return 0;
}

tracker_clip_result tracker_clip_run(const void* tracker, size_t tracker_size, const uint8_t* clip,
                                     size_t clip_size, void* workspace, size_t workspace_size,
                                     uint16_t* pixels, int32_t perturb_frame) {
  tracker_clip_result result = {PUPPET_OK, 0, 0, 0, PUPPET_FNV_OFFSET};
  tracker_clip_header h;
  if (tracker_clip_read_header(clip, clip_size, &h) != 0) {
    result.status = PUPPET_ERROR_BAD_ARGUMENT;
    return result;
  }
  size_t need = 0;
  result.status = puppet_tracker_workspace_size(tracker, tracker_size, &need);
  if (result.status != PUPPET_OK) return result;
  result.workspace = (uint32_t)need;
  puppet_tracker* t = NULL;
  result.status = puppet_tracker_init(workspace, workspace_size, tracker, tracker_size, &t);
  if (result.status != PUPPET_OK) return result;
  const size_t n = (size_t)h.width * h.height;
  for (uint32_t f = 0; f < h.frames; ++f) {
    const uint8_t* frame = clip + PUPPET_DEPTH_CLIP_HEADER_BYTES + 2 * n * f;
    for (size_t i = 0; i < n; ++i) pixels[i] = read_u16(frame + 2 * i);
    puppet_depth_image image;
    memset(&image, 0, sizeof image);
    image.pixels = pixels;
    image.width = h.width;
    image.height = h.height;
    image.format = h.format;
    image.flags = h.flags;
    puppet_user_frame user;
    result.status = puppet_tracker_step(t, &image, &user);
    if (result.status != PUPPET_OK) return result;
    puppet_tracker_trace trace;
    result.status = puppet_tracker_trace_get(t, &trace);
    if (result.status != PUPPET_OK) return result;
    if ((int32_t)f == perturb_frame) user.position_mm[0][0] ^= 1;
    for (int j = 0; j < PUPPET_USER_JOINTS; ++j) {
      for (int c = 0; c < 3; ++c) result.hash = fnv1a_i32(result.hash, user.position_mm[j][c]);
    }
    result.hash = fnv1a_bytes(result.hash, user.tracking, PUPPET_USER_JOINTS);
    result.hash = fnv1a_bytes(result.hash, &user.user_present, 1);
    result.hash =
        fnv1a_bytes(result.hash, trace.mask, PUPPET_TRACKER_WIDTH * PUPPET_TRACKER_HEIGHT);
    for (uint32_t s = 0; s < trace.sampled_pixels; ++s) {
      result.hash = fnv1a_i32(result.hash, (int32_t)trace.sample_pixel[s]);
      result.hash = fnv1a_bytes(result.hash, trace.sample_part + s, 1);
    }
    result.present += user.user_present ? 1u : 0u;
    ++result.frames;
  }
  return result;
}
