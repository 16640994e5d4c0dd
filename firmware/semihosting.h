/* semihosting.h: the ARM semihosting calls the firmware uses (`bkpt 0xab` on a Cortex-M). QEMU
 * serves them with -semihosting-config enable=on,target=native; on a board a debug probe does,
 * or (as a module's real firmware would) the drive's own I/O replaces them (docs/embedded.md). */
#ifndef MRM_FIRMWARE_SEMIHOSTING_H
#define MRM_FIRMWARE_SEMIHOSTING_H

#include <stddef.h>
#include <stdint.h>

#define SEMI_SYS_OPEN 0x01
#define SEMI_SYS_WRITE0 0x04
#define SEMI_SYS_WRITE 0x05
#define SEMI_SYS_READ 0x06
#define SEMI_SYS_EXIT_EXTENDED 0x20

static inline int semi_call(int op, const void* arg) {
  register int r0 __asm__("r0") = op;
  register const void* r1 __asm__("r1") = arg;
  __asm__ volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}

/* Opens a host file; ":tt" is the console: mode 0 its stdin, mode 4 its stdout. */
static inline int semi_open(const char* name, int mode) {
  size_t len = 0;
  while (name[len]) ++len;
  const uintptr_t a[3] = {(uintptr_t)name, (uintptr_t)mode, len};
  return semi_call(SEMI_SYS_OPEN, a);
}

/* The number of bytes NOT written (0: all). */
static inline int semi_write(int fd, const void* p, size_t n) {
  const uintptr_t a[3] = {(uintptr_t)fd, (uintptr_t)p, n};
  return semi_call(SEMI_SYS_WRITE, a);
}

/* The number of bytes NOT read (0: all; n: end of file). May read fewer from a pipe. */
static inline int semi_read(int fd, void* p, size_t n) {
  const uintptr_t a[3] = {(uintptr_t)fd, (uintptr_t)p, n};
  return semi_call(SEMI_SYS_READ, a);
}

/* A NUL-terminated message to the console's stderr (QEMU writes SYS_WRITE0 there). */
static inline void semi_log(const char* s) { semi_call(SEMI_SYS_WRITE0, s); }

/* Exits the emulator with `code` as its exit status (plain SYS_EXIT gives only 0 or 1 on AArch32). */
static inline __attribute__((noreturn)) void semi_exit(int code) {
  const uintptr_t a[2] = {0x20026 /* ADP_Stopped_ApplicationExit */, (uintptr_t)code};
  semi_call(SEMI_SYS_EXIT_EXTENDED, a);
  for (;;) {
  }
}

#endif /* MRM_FIRMWARE_SEMIHOSTING_H */
