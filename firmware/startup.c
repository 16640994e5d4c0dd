/* startup.c: vector table and reset for QEMU's mps2-an386 (Cortex-M4F) and mps2-an500
 * (Cortex-M7); linked with -nostartfiles and mps2.ld.
 *
 * Reset_Handler, in this order:
 *   1. enables the FPU (CPACR), before any compiled code runs: with -mfloat-abi=hard the compiler
 *      may use VFP anywhere (memcpy, a prologue's vpush); the FPU is off at reset, on the silicon
 *      as in QEMU, and the first VFP instruction would be a UsageFault (NOCP);
 *   2. copies .data from its load address, zeroes .bss;
 *   3. runs the static constructors (__libc_init_array), main(), and exits with its status.
 * An unexpected exception prints its number and CFSR through semihosting and exits with
 * 128 + the exception number (131: HardFault), so that a crash ends the emulator, never hangs it. */
#include <stdint.h>

#include "semihosting.h"

extern uint32_t __StackTop, __data_start__, __data_end__, __data_load__, __bss_start__, __bss_end__;
extern void __libc_init_array(void);
extern int main(void);

/* -nostartfiles drops crti.o and crtbegin.o: newlib's __libc_init_array still calls _init, and
 * C++ objects registered with __cxa_atexit need __dso_handle. */
void _init(void) {}
void _fini(void) {}
void* __dso_handle = 0;

/* newlib's exit() ends in _exit: the status goes to the emulator (libnosys' _exit would spin). */
__attribute__((noreturn)) void _exit(int code) { semi_exit(code); }

__attribute__((noreturn)) void reset_c(void) {
  for (uint32_t *s = &__data_load__, *d = &__data_start__; d < &__data_end__;) *d++ = *s++;
  for (uint32_t* d = &__bss_start__; d < &__bss_end__;) *d++ = 0;
  __libc_init_array();
  semi_exit(main());
}

/* Naked, pure assembly: no compiler-generated code (which may use VFP) before the FPU is on. */
__attribute__((naked, noreturn)) void Reset_Handler(void) {
  __asm__ volatile(
      "ldr r0, =0xE000ED88   \n" /* SCB->CPACR */
      "ldr r1, [r0]          \n"
      "orr r1, r1, #0xF00000 \n" /* CP10, CP11: full access */
      "str r1, [r0]          \n"
      "dsb                   \n"
      "isb                   \n"
      "b reset_c             \n");
}

__attribute__((noreturn)) void Fault_Handler(void) {
  uint32_t ipsr;
  __asm__ volatile("mrs %0, ipsr" : "=r"(ipsr));
  static const char hex[] = "0123456789abcdef";
  char msg[] = "mrm firmware: fault: exception #xx, CFSR=xxxxxxxx\n";
  msg[32] = hex[(ipsr >> 4) & 0xF];
  msg[33] = hex[ipsr & 0xF];
  const uint32_t cfsr = *(volatile uint32_t*)0xE000ED28;
  for (int i = 0; i < 8; ++i) msg[41 + i] = hex[(cfsr >> (28 - 4 * i)) & 0xF];
  semi_log(msg);
  semi_exit(128 + (int)(ipsr & 0x1FF));
}

typedef void (*vector)(void);
/* 16 system vectors and 32 interrupts (the mps2 uses IRQ0..31); none is expected here. */
__attribute__((section(".isr_vector"), used)) const vector g_vectors[16 + 32] = {
    (vector)&__StackTop, /* 0: initial MSP */
    Reset_Handler,       /* 1: reset */
    Fault_Handler,       /* 2: NMI */
    Fault_Handler,       /* 3: HardFault */
    Fault_Handler,       /* 4: MemManage */
    Fault_Handler,       /* 5: BusFault */
    Fault_Handler,       /* 6: UsageFault */
    0,
    0,
    0,
    0,             /* 7-10: reserved */
    Fault_Handler, /* 11: SVCall */
    Fault_Handler, /* 12: DebugMon */
    0,             /* 13: reserved */
    Fault_Handler, /* 14: PendSV */
    Fault_Handler, /* 15: SysTick */
    [16 ... 47] = Fault_Handler,
};
