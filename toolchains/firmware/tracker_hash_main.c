/* puppet-tracker-hash TRACKER DEPTHCLIP [--perturb FRAME]: a tracker file over a clip of depth
 * frames (tracker_clip.h), printing the frames, the frames with a user, the workspace and the
 * fingerprint of every output bit. scripts/cross.sh holds each ARM Linux target's line to the
 * host's. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "clip_run.h"
#include "read_file.h"
#include "tracker_clip.h"

int main(int argc, char** argv) {
  static const char* kName = "puppet-tracker-hash";
  long perturb = -1;
  if (argc == 5 && strcmp(argv[3], "--perturb") == 0) {
    char* end = NULL;
    perturb = strtol(argv[4], &end, 10);
    if (*end != '\0' || perturb < 0) argc = 0;
  }
  if (argc != 3 && argc != 5) {
    fprintf(stderr, "usage: %s TRACKER DEPTHCLIP [--perturb FRAME]\n", kName);
    return 2;
  }
  size_t tracker_size = 0, clip_size = 0;
  unsigned char* tracker = read_whole_file(kName, argv[1], &tracker_size);
  unsigned char* clip = tracker ? read_whole_file(kName, argv[2], &clip_size) : NULL;
  tracker_clip_header h;
  if (clip == NULL || tracker_clip_read_header(clip, clip_size, &h) != 0) {
    if (clip) fprintf(stderr, "%s: %s: not a whole depth clip (PUPDCLIP)\n", kName, argv[2]);
    free(tracker);
    free(clip);
    return 1;
  }
  size_t workspace_size = 0;
  const puppet_status s = puppet_tracker_workspace_size(tracker, tracker_size, &workspace_size);
  int code = 1;
  if (s != PUPPET_OK) {
    fprintf(stderr, "%s: %s: %s\n", kName, argv[1], puppet_status_message(s));
  } else {
    void* workspace = malloc(workspace_size);
    uint16_t* pixels = malloc(2u * h.width * h.height);
    if (workspace != NULL && pixels != NULL) {
      const tracker_clip_result r =
          tracker_clip_run(tracker, tracker_size, clip, clip_size, workspace, workspace_size,
                           pixels, (int32_t)perturb);
      char hex[17];
      clip_hash_hex(r.hash, hex);
      printf("puppet tracker clip: %u frames, a user in %u, workspace %u bytes, hash 0x%s\n",
             (unsigned)r.frames, (unsigned)r.present, (unsigned)r.workspace, hex);
      if (r.status == PUPPET_OK) {
        code = 0;
      } else {
        fprintf(stderr, "%s: %s\n", kName, puppet_status_message(r.status));
      }
    }
    free(workspace);
    free(pixels);
  }
  free(tracker);
  free(clip);
  return code;
}
