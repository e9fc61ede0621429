// What the target does in one instruction that the portable code spells out. The fixed-point
// code is written for the smallest target (Cortex-M0: no divide, no count-leading-zeros,
// 32 x 32 -> 64-bit multiplies from __aeabi_lmul); on a 64-bit desktop or board the same
// results come from the hardware, bit for bit (the tests run both paths on the host).
#pragma once

// A 64-bit integer divide and a count-leading-zeros instruction, neither a library call.
#if defined(__x86_64__) || defined(__aarch64__)
#define PUPPET_RT_HARDWARE_DIVIDE_AND_CLZ 1
#else
#define PUPPET_RT_HARDWARE_DIVIDE_AND_CLZ 0
#endif
