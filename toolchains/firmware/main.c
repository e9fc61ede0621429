/* The example firmware: the model and a recorded clip sit in flash, the workspace is a
 * static array, the runtime runs over every frame, and the fingerprint of all outputs goes
 * out through semihosting. The exit code is 0 when every frame stepped. This is the file to
 * start from on your own board: swap the clip for your sensor's frames and the fingerprint
 * for your renderer. */
#include <stdint.h>

#include "clip_run.h"
#include "puppet/puppet.h"
#include "semihosting.h"

#ifndef FIRMWARE_WORKSPACE_BYTES
#define FIRMWARE_WORKSPACE_BYTES 8192 /* at least what `puppet-run check MODEL` prints */
#endif
#ifndef FIRMWARE_MAX_JOINTS
#define FIRMWARE_MAX_JOINTS 64
#endif
#ifndef FIRMWARE_PERTURB_FRAME
#define FIRMWARE_PERTURB_FRAME -1 /* >= 0 only in the negative-control build */
#endif

extern const uint8_t firmware_model[], firmware_model_end[];
extern const uint8_t firmware_clip[], firmware_clip_end[];

static uint64_t workspace[FIRMWARE_WORKSPACE_BYTES / 8]; /* 8-byte aligned */
static int32_t rotations[4 * FIRMWARE_MAX_JOINTS];

/* Decimal digits of `value` into `out`, which has room for 11 bytes. */
static void decimal(uint32_t value, char* out) {
  char digits[10];
  int n = 0;
  do {
    digits[n++] = (char)('0' + value % 10);
    value /= 10;
  } while (value != 0);
  while (n > 0) *out++ = digits[--n];
  *out = '\0';
}

/* `label` then `value` in decimal. */
static void write_count(const char* label, uint32_t value) {
  char number[11];
  decimal(value, number);
  semihost_write(label);
  semihost_write(number);
}

int main(void) {
  const uint32_t model_size = (uint32_t)(firmware_model_end - firmware_model);
  const uint32_t frames = (uint32_t)(firmware_clip_end - firmware_clip) / PUPPET_CLIP_FRAME_BYTES;
  const clip_run_result r =
      clip_run(firmware_model, model_size, firmware_clip, frames, workspace, sizeof workspace,
               rotations, FIRMWARE_MAX_JOINTS, FIRMWARE_PERTURB_FRAME);
  char hex[17];
  clip_hash_hex(r.hash, hex);
  write_count("puppet clip: ", r.frames);
  write_count(" frames, ", r.joints);
  write_count(" joints, workspace ", r.workspace);
  semihost_write(" bytes, hash 0x");
  semihost_write(hex);
  semihost_write("\n");
  if (r.status != PUPPET_OK) {
    semihost_write("puppet firmware: ");
    semihost_write(puppet_status_message(r.status));
    semihost_write("\n");
    return 1;
  }
  return 0;
}
