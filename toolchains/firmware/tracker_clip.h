/* The tracker's part of the embedded proof: a tracker file over a clip of depth frames, with
 * a fingerprint of every output bit (each frame's user frame, its mask and its samples'
 * parts), the same on every target. puppet-tracker-hash runs it on a Linux host or board. */
#ifndef PUPPET_EXAMPLE_TRACKER_CLIP_H
#define PUPPET_EXAMPLE_TRACKER_CLIP_H

#include <stddef.h>
#include <stdint.h>

#include "puppet/tracker.h"

#ifdef __cplusplus
extern "C" {
#endif

/* A depth clip file: a 20-byte header, "PUPDCLIP", width u16, height u16, format u8
 * (puppet_depth_format), flags u8 (PUPPET_DEPTH_*), reserved u16 (0), frames u32, all
 * little-endian; then the frames, width * height u16 each, row-major. RAW11 frames use the
 * tracker file's nominal table. `puppet-run depth-frames DEPTH OUT` writes one. */
#define PUPPET_DEPTH_CLIP_HEADER_BYTES 20u

typedef struct tracker_clip_header {
  uint16_t width, height;
  uint8_t format, flags;
  uint32_t frames;
} tracker_clip_header;

/* 0 and the header filled when `bytes` start with a well-formed header whose frames are
 * all there; else -1. */
int tracker_clip_read_header(const uint8_t* bytes, size_t size, tracker_clip_header* header);

typedef struct tracker_clip_result {
  puppet_status status; /* PUPPET_OK, or the first error */
  uint32_t frames;      /* frames stepped */
  uint32_t present;     /* frames with a user */
  uint32_t workspace;   /* the workspace bytes the file needs on this target */
  uint64_t hash;        /* FNV-1a 64 over every frame's outputs */
} tracker_clip_result;

/* Steps every frame of the clip through a tracker on `workspace` (at least the file's
 * workspace size) and hashes, per frame: the 60 positions and 20 tracking states and
 * user_present of the user frame, the trace's mask and each sample's index and part.
 * `pixels` has room for one frame (width * height u16: the clip's bytes may be unaligned).
 * `perturb_frame` >= 0 flips the lowest bit of that frame's first coordinate before it is
 * hashed: the negative control. */
tracker_clip_result tracker_clip_run(const void* tracker, size_t tracker_size, const uint8_t* clip,
                                     size_t clip_size, void* workspace, size_t workspace_size,
                                     uint16_t* pixels, int32_t perturb_frame);

#ifdef __cplusplus
}
#endif

#endif /* PUPPET_EXAMPLE_TRACKER_CLIP_H */
