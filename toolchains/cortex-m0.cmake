# Cortex-M0 (ARMv6-M: no FPU, no hardware divide, 32 x 32 -> 32 multiply only; RP2040,
# STM32F0, nRF51). The runtime's portable paths serve it; the build proves it needs no
# soft-float helper. ARMv6-M code runs on ARMv7-M, so QEMU's Cortex-M3 board mps2-an385
# runs this build's firmware.
set(PUPPET_CPU_FLAGS "-mcpu=cortex-m0 -mthumb -mfloat-abi=soft")
set(PUPPET_FIRMWARE_MACHINE mps2-an385)
include(${CMAKE_CURRENT_LIST_DIR}/arm-none-eabi.cmake)
