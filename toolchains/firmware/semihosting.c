#include "semihosting.h"

enum {
  kSysWrite0 = 0x04,
  kSysExitExtended = 0x20,
  kApplicationExit = 0x20026 /* ADP_Stopped_ApplicationExit */
};

/* The call: operation in r0, argument in r1, BKPT 0xAB on M-profile cores; result in r0. */
static uint32_t semihost_call(uint32_t operation, const void* argument) {
  register uint32_t r0 __asm__("r0") = operation;
  register const void* r1 __asm__("r1") = argument;
  __asm__ volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}

void semihost_write(const char* text) {
  (void)semihost_call(kSysWrite0, text);
}

void semihost_exit(uint32_t code) {
  const uint32_t block[2] = {kApplicationExit, code};
  (void)semihost_call(kSysExitExtended, block);
  for (;;) {
  }
}
