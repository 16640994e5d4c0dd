/* mrm/pil/link.h: the byte stream between a joint module's firmware in the emulator and the host
 * (processor-in-the-loop and replay, docs/embedded.md). Plain C, shared by the firmware
 * (firmware/joint_main.c) and the host (src/pil/). Little-endian on both ends; the structs
 * have no padding on x86-64 and AArch32 (checked by the host's static_asserts).
 *
 * The stream is the emulator's semihosting console: the firmware reads QEMU's stdin and writes
 * its stdout (SYS_READ / SYS_WRITE on ":tt"), which the host holds as pipes.
 *
 *   firmware -> host  mrm_link_hello, once at start
 *   host -> firmware  a frame: mrm_link_header, then its payload by kind:
 *     CONFIG          mrm_jc_config             -> mrm_link_config_reply
 *     CONFIG_BUILTIN  uint32_t index            -> mrm_link_config_reply (a config compiled into
 *                                                  the image from an export-firmware header)
 *     RESET           mrm_link_signals          -> mrm_link_reply (u = 0)
 *     UPDATE          mrm_link_signals          -> mrm_link_reply
 *     EXIT            nothing                   -> the firmware exits with status 0
 *   End of the stream also makes the firmware exit with 0.
 */
#ifndef MRM_PIL_LINK_H
#define MRM_PIL_LINK_H

#include <stdint.h>

#include "mrm/controllers/joint_controller.h"

#define MRM_LINK_MAGIC 0x4B4E4C4Du /* "MLNK" */
#define MRM_LINK_VERSION 1

#define MRM_LINK_CONFIG 1u
#define MRM_LINK_CONFIG_BUILTIN 2u
#define MRM_LINK_RESET 3u
#define MRM_LINK_UPDATE 4u
#define MRM_LINK_EXIT 5u

typedef struct mrm_link_hello {
  uint32_t magic;           /* MRM_LINK_MAGIC */
  uint32_t version;         /* MRM_LINK_VERSION */
  uint32_t abi_version;     /* MRM_JC_ABI_VERSION of the firmware's controller library */
  uint32_t real_size;       /* sizeof(mrm_jc_real): 4 float, 8 double */
  uint32_t cpuid;           /* the processor's CPUID register (0x410FC24x: Cortex-M4) */
  uint32_t builtin_configs; /* configs compiled into the image (CONFIG_BUILTIN), 0: none */
  uint32_t timer_overhead;  /* timer ticks of an empty measurement (subtracted by the host) */
  uint32_t reserved;
} mrm_link_hello;

typedef struct mrm_link_header {
  uint32_t kind; /* MRM_LINK_* */
  uint32_t seq;  /* echoed in the reply */
} mrm_link_header;

typedef struct mrm_link_signals {
  mrm_jc_real dt; /* s, the control period (UPDATE) */
  mrm_jc_signals signals;
} mrm_link_signals;

typedef struct mrm_link_reply {
  mrm_jc_status status;
  uint32_t seq;
  uint32_t ticks;    /* timer ticks (25 MHz of the emulator's virtual clock) of mrm_jc_update */
  uint32_t reserved; /* keeps u 8-aligned in double */
  mrm_jc_real u;     /* N m, MOTOR side */
} mrm_link_reply;

typedef struct mrm_link_config_reply {
  mrm_jc_status status;
  uint32_t seq;
  char gain[48];     /* mrm_jc_problem.gain (truncated), "" when OK */
  char expected[96]; /* mrm_jc_problem.expected (truncated) */
} mrm_link_config_reply;

#endif /* MRM_PIL_LINK_H */
