/* The example's whole job, the same on every target: run a model over a clip of user frames
 * and fingerprint every output bit. The firmware calls it on data in flash with a static
 * workspace; puppet-clip-hash calls it on files on a Linux host or board. Equal
 * fingerprints on two targets mean their runtimes computed the same bits. */
#ifndef PUPPET_EXAMPLE_CLIP_RUN_H
#define PUPPET_EXAMPLE_CLIP_RUN_H

#include <stddef.h>
#include <stdint.h>

#include "puppet/puppet.h"

#ifdef __cplusplus
extern "C" {
#endif

/* A clip file is whole puppet_user_frame records, 264 bytes each, nothing else:
 * position_mm (20 x 3 int32, little-endian), tracking (20 bytes), user_present (1 byte) and
 * 3 reserved bytes. `puppet-run frames RECORDING OUT` writes one. */
#define PUPPET_CLIP_FRAME_BYTES 264u

typedef struct clip_run_result {
  puppet_status status; /* PUPPET_OK, or the first error */
  uint32_t frames;      /* frames stepped */
  uint32_t joints;      /* the character's joints */
  uint32_t workspace;   /* the workspace bytes the model needs on this target */
  uint64_t hash;        /* FNV-1a 64 over every frame's output, byte by byte */
} clip_run_result;

/* Steps `frame_count` frames of `frames` (PUPPET_CLIP_FRAME_BYTES each, any alignment)
 * through an instance on `workspace` and hashes each pose: the rotations of every joint,
 * the root translation, the class and the user weight, as little-endian bytes.
 * `rotations` has room for 4 * `joint_capacity` int32. `perturb_frame` >= 0 flips the lowest
 * bit of that frame's first rotation before it is hashed: the negative control that shows
 * a comparison of fingerprints can fail. */
clip_run_result clip_run(const void* model, size_t model_size, const uint8_t* frames,
                         uint32_t frame_count, void* workspace, size_t workspace_size,
                         int32_t* rotations, uint32_t joint_capacity, int32_t perturb_frame);

/* "0123456789abcdef" of a 64-bit value into `out` (17 bytes with the NUL). */
void clip_hash_hex(uint64_t hash, char out[17]);

#ifdef __cplusplus
}
#endif

#endif /* PUPPET_EXAMPLE_CLIP_RUN_H */
