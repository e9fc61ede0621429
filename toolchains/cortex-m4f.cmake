# Cortex-M4 with its single-precision FPU (STM32F4, nRF52, ...; QEMU's mps2-an386). The
# runtime uses no floating point; the hard-float ABI is what such a board's firmware uses.
set(PUPPET_CPU_FLAGS "-mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard")
set(PUPPET_FIRMWARE_MACHINE mps2-an386)
include(${CMAKE_CURRENT_LIST_DIR}/arm-none-eabi.cmake)
