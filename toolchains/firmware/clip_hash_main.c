/* puppet-clip-hash MODEL CLIP [--perturb FRAME]: the firmware's job on a hosted target (the
 * desktop, or an ARM Linux board under qemu-user), reading the same two files the firmware
 * carries in flash and printing the same line. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "clip_run.h"
#include "read_file.h"

int main(int argc, char** argv) {
  long perturb = -1;
  if (argc == 5 && strcmp(argv[3], "--perturb") == 0) {
    char* end = NULL;
    perturb = strtol(argv[4], &end, 10);
    if (*end != '\0' || perturb < 0) argc = 0;
  }
  if (argc != 3 && argc != 5) {
    fprintf(stderr, "usage: puppet-clip-hash MODEL CLIP [--perturb FRAME]\n");
    return 2;
  }
  size_t model_size = 0, clip_size = 0;
  unsigned char* model =
      read_whole_file("puppet-clip-hash", argv[1], &model_size); /* malloc: 8-byte aligned */
  unsigned char* clip = model ? read_whole_file("puppet-clip-hash", argv[2], &clip_size) : NULL;
  if (clip == NULL) {
    free(model);
    return 1;
  }
  if (clip_size % PUPPET_CLIP_FRAME_BYTES != 0) {
    fprintf(stderr, "puppet-clip-hash: %s: %zu bytes is not a whole number of %u-byte frames\n",
            argv[2], clip_size, PUPPET_CLIP_FRAME_BYTES);
    free(model);
    free(clip);
    return 1;
  }
  size_t workspace_size = 0;
  puppet_status status = puppet_workspace_size(model, model_size, &workspace_size);
  int code = 1;
  if (status != PUPPET_OK) {
    fprintf(stderr, "puppet-clip-hash: %s: %s\n", argv[1], puppet_status_message(status));
  } else {
    void* workspace = malloc(workspace_size);
    int32_t* rotations = malloc(4 * sizeof(int32_t) * 1024);
    if (workspace != NULL && rotations != NULL) {
      const clip_run_result r =
          clip_run(model, model_size, clip, (uint32_t)(clip_size / PUPPET_CLIP_FRAME_BYTES),
                   workspace, workspace_size, rotations, 1024, (int32_t)perturb);
      char hex[17];
      clip_hash_hex(r.hash, hex);
      printf("puppet clip: %u frames, %u joints, workspace %u bytes, hash 0x%s\n",
             (unsigned)r.frames, (unsigned)r.joints, (unsigned)r.workspace, hex);
      if (r.status == PUPPET_OK) {
        code = 0;
      } else {
        fprintf(stderr, "puppet-clip-hash: %s\n", puppet_status_message(r.status));
      }
    }
    free(workspace);
    free(rotations);
  }
  free(model);
  free(clip);
  return code;
}
