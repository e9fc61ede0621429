/* QEMU's MPS2 boards (AN385: Cortex-M3, AN386: Cortex-M4) have 4 MB of SRAM at 0 and 4 MB at
 * 0x20000000. The sizes here are those of a modest real part (1 MB flash, 256 KB RAM), so
 * the build fails the way it would on a board when the image or the RAM grows too big. For
 * your own board: its flash and RAM origins and lengths, and nothing else changes. */
MEMORY
{
  FLASH (rx) : ORIGIN = 0x00000000, LENGTH = 1M
  RAM (rwx)  : ORIGIN = 0x20000000, LENGTH = 256K
}

ENTRY(reset_handler)

SECTIONS
{
  .vectors : { KEEP(*(.vectors)) } > FLASH
  .text : { *(.text .text.*) } > FLASH
  /* the model and the clip: read in place, as the runtime reads a model from flash */
  .rodata : { . = ALIGN(8); *(.rodata .rodata.*) . = ALIGN(8); } > FLASH
  .ARM.exidx : { *(.ARM.exidx*) } > FLASH
  .data : { . = ALIGN(4); __data_start = .; *(.data .data.*) . = ALIGN(4); __data_end = .; } > RAM AT > FLASH
  __data_load = LOADADDR(.data);
  .bss (NOLOAD) : { . = ALIGN(8); __bss_start = .; *(.bss .bss.* COMMON) . = ALIGN(4); __bss_end = .; } > RAM
  /* the stack takes what is left, growing down from the top of RAM */
  __stack_top = ORIGIN(RAM) + LENGTH(RAM);
  /* at least 4 KB of it */
  ASSERT(__bss_end + 4096 <= __stack_top, "no room left for the stack")
}
