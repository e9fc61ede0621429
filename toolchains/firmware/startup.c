/* Reset and the vector table for a Cortex-M (ARMv6-M and ARMv7-M alike): set up RAM the way
 * C expects it (.data copied from flash, .bss zeroed), turn the FPU on where there is one,
 * run main, and report its result. The symbols come from mps2.ld. */
#include <stdint.h>

#include "semihosting.h"

extern uint32_t __data_load[], __data_start[], __data_end[], __bss_start[], __bss_end[];
extern uint32_t __stack_top[];
int main(void);

void reset_handler(void) __attribute__((noreturn));
void reset_handler(void) {
  const uint32_t* from = __data_load;
  for (uint32_t* to = __data_start; to < __data_end;) *to++ = *from++;
  for (uint32_t* to = __bss_start; to < __bss_end;) *to++ = 0;
#if defined(__ARM_FP)
  /* CPACR: full access to coprocessors 10 and 11 (the FPU), before any FPU instruction. */
  *(volatile uint32_t*)0xE000ED88u |= 0xFu << 20;
  __asm__ volatile("dsb\n\tisb" ::: "memory");
#endif
  semihost_exit((uint32_t)main());
}

/* A fault of any kind ends the run with a code of its own instead of a silent hang. */
static void fault_handler(void) {
  semihost_write("puppet firmware: fault\n");
  semihost_exit(99);
}

typedef void (*vector)(void);
__attribute__((section(".vectors"), used)) static const vector kVectors[16] = {
    (vector)(uintptr_t)__stack_top, /* the initial stack pointer */
    reset_handler,
    fault_handler, /* NMI */
    fault_handler, /* HardFault */
    fault_handler, /* MemManage (ARMv7-M) */
    fault_handler, /* BusFault */
    fault_handler, /* UsageFault */
    0,
    0,
    0,
    0,
    fault_handler, /* SVCall */
    fault_handler, /* DebugMonitor */
    0,
    fault_handler, /* PendSV */
    fault_handler, /* SysTick */
};
