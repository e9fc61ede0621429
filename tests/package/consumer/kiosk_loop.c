/* A kiosk app's loop on the C API, complete: load a model, give the runtime one workspace,
 * then per frame take the sensor's skeleton, step, and hand the pose to the renderer. Here
 * the "sensor" is a clip file (puppet-run frames RECORDING CLIP) read at 30 frames a
 * second's worth, and the "renderer" prints whenever the class changes; swap those two
 * functions for your Kinect source and your engine.
 *
 *   kiosk_loop MODEL CLIP */
#include <puppet/puppet.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The whole file in 8-byte-aligned memory (malloc's alignment): the runtime reads the model
 * in place, so the bytes must stay put while the instance lives. */
static void* read_file(const char* path, size_t* size) {
  FILE* f = fopen(path, "rb");
  if (f == NULL) return NULL;
  fseek(f, 0, SEEK_END);
  const long n = ftell(f);
  fseek(f, 0, SEEK_SET);
  void* bytes = n > 0 ? malloc((size_t)n) : NULL;
  if (bytes != NULL && fread(bytes, 1, (size_t)n, f) != (size_t)n) {
    free(bytes);
    bytes = NULL;
  }
  fclose(f);
  *size = (size_t)n;
  return bytes;
}

/* The sensor: the next frame of the clip (264-byte records, little-endian, this host is
 * too), or 0 at its end. A live app would read the Kinect's skeleton here. */
static int next_frame(const unsigned char* clip, size_t clip_size, size_t* at,
                      puppet_user_frame* frame) {
  if (*at + 264 > clip_size) return 0;
  memset(frame, 0, sizeof *frame);
  memcpy(frame->position_mm, clip + *at, sizeof frame->position_mm);
  memcpy(frame->tracking, clip + *at + 240, sizeof frame->tracking);
  frame->user_present = clip[*at + 260];
  *at += 264;
  return 1;
}

/* The renderer: a real app sets its rig's bones from pose->rotations_q30 (w, x, y, z per
 * joint, / 2^30) and the root from root_translation_mm. */
static void render(const puppet_instance* p, const puppet_character_pose* pose, long frame,
                   int* last_class) {
  if (pose->class_index != *last_class) {
    const char* name =
        pose->class_index >= 0 ? puppet_class_name(p, (uint32_t)pose->class_index) : "-";
    printf("frame %ld: class %s\n", frame, name);
    *last_class = pose->class_index;
  }
}

int main(int argc, char** argv) {
  if (argc != 3) {
    fprintf(stderr, "usage: kiosk_loop MODEL CLIP\n");
    return 2;
  }
  size_t model_size = 0, clip_size = 0;
  void* model = read_file(argv[1], &model_size);
  unsigned char* clip = read_file(argv[2], &clip_size);
  if (model == NULL || clip == NULL) {
    fprintf(stderr, "kiosk_loop: cannot read %s\n", model == NULL ? argv[1] : argv[2]);
    return 1;
  }

  /* Check the model and size the workspace once, at start. */
  puppet_model_info info;
  puppet_status status = puppet_model_check(model, model_size, &info);
  if (status != PUPPET_OK) {
    fprintf(stderr, "kiosk_loop: %s: %s\n", argv[1], info.message);
    return 1;
  }
  void* workspace = malloc(info.workspace_bytes); /* or a static array on a board */
  int32_t* rotations = malloc(4 * sizeof(int32_t) * info.character_joints);
  puppet_instance* p = NULL;
  status = puppet_instance_init(workspace, info.workspace_bytes, model, model_size, &p);
  if (status != PUPPET_OK || rotations == NULL) {
    fprintf(stderr, "kiosk_loop: %s\n", puppet_status_message(status));
    return 1;
  }
  printf("%s: %u joints, %u classes, workspace %u bytes\n", puppet_model_name(p),
         info.character_joints, info.classes, info.workspace_bytes);

  /* The loop: one step per sensor frame. Nothing in it allocates. */
  puppet_character_pose pose;
  memset(&pose, 0, sizeof pose);
  pose.rotations_q30 = rotations;
  pose.joint_capacity = info.character_joints;
  puppet_user_frame frame;
  size_t at = 0;
  long frames = 0;
  int last_class = -2;
  while (next_frame(clip, clip_size, &at, &frame)) {
    status = puppet_step(p, &frame, &pose);
    if (status != PUPPET_OK) {
      fprintf(stderr, "kiosk_loop: frame %ld: %s\n", frames, puppet_status_message(status));
      return 1;
    }
    render(p, &pose, frames++, &last_class);
  }
  printf("%ld frames\n", frames);
  /* A new visitor: puppet_reset(p). Nothing to free but what the app allocated. */
  free(rotations);
  free(workspace);
  free(clip);
  free(model);
  return 0;
}
