/* ARM semihosting: the debugger (here QEMU) carries out a few system calls for the target,
 * so the firmware can print and pass an exit code back without a UART driver. On a board
 * without a debugger attached, replace these two with your UART and a reset or a halt. */
#ifndef PUPPET_EXAMPLE_SEMIHOSTING_H
#define PUPPET_EXAMPLE_SEMIHOSTING_H

#include <stdint.h>

void semihost_write(const char* text); /* SYS_WRITE0: a NUL-terminated string */
void semihost_exit(uint32_t code) __attribute__((noreturn)); /* SYS_EXIT_EXTENDED */

#endif
