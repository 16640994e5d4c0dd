/* joint_main.c: one joint module's firmware for the emulator (docs/embedded.md). It runs the
 * module's controller through the C interface (mrm/controllers/joint_controller.h) on the frames
 * of mrm/pil/link.h, read from and written to the semihosting console (QEMU's stdin and stdout,
 * pipes of the host): the same image serves the replay of a recorded trace and the
 * processor-in-the-loop run. It reads its controller's config from the stream (what a drive's
 * commissioning would download) or, built with -DMRM_FIRMWARE_CONFIG_HEADER="FILE.h" from
 * `mrm-ftc export-firmware`, takes one compiled in.
 *
 * Each update is timed with the CMSDK timer0 (25 MHz of the emulator's virtual clock; with
 * QEMU's -icount shift=S one instruction is 2^S ns, so instructions = ticks * 40 / 2^S). Only
 * mrm_jc_update is inside the measurement; the link's own calls are not. */
#include <stddef.h>
#include <stdint.h>

#include "mrm/controllers/joint_controller.h"
#include "mrm/pil/link.h"
#include "semihosting.h"

#ifdef MRM_FIRMWARE_CONFIG_HEADER
#include MRM_FIRMWARE_CONFIG_HEADER
#define BUILTIN_CONFIGS MRM_FIRMWARE_JOINTS
#else
#define BUILTIN_CONFIGS 0
#endif

#define TIMER0_CTRL (*(volatile uint32_t*)0x40000000u)
#define TIMER0_VALUE (*(volatile uint32_t*)0x40000004u)
#define TIMER0_RELOAD (*(volatile uint32_t*)0x40000008u)
#define CPUID (*(volatile uint32_t*)0xE000ED00u)

/* Test images only (firmware/CMakeLists.txt: mrm_joint_test_hang_m4f.elf, _fault_): after
 * MRM_FIRMWARE_TEST_FAIL_AFTER updates the firmware hangs (MRM_FIRMWARE_TEST_FAIL == 1) or executes
 * an undefined instruction (2), so that the host's handling of a module that stops answering or
 * crashes can be tested. */
#ifdef MRM_FIRMWARE_TEST_FAIL_AFTER
static uint32_t updates_done;
static void test_failure(void) {
  if (++updates_done <= MRM_FIRMWARE_TEST_FAIL_AFTER) return;
#if MRM_FIRMWARE_TEST_FAIL == 1
  for (;;) {
  }
#else
  __asm__ volatile("udf #0");
#endif
}
#else
static void test_failure(void) {}
#endif

static int in_fd, out_fd;

/* Reads exactly n bytes (SYS_READ may return fewer from a pipe); 0 at the end of the stream. */
static int read_full(void* p, size_t n) {
  unsigned char* b = (unsigned char*)p;
  while (n) {
    const int left = semi_read(in_fd, b, n);
    if (left < 0 || (size_t)left == n) return 0;
    b += n - (size_t)left;
    n = (size_t)left;
  }
  return 1;
}

static void write_full(const void* p, size_t n) {
  if (semi_write(out_fd, p, n) != 0) semi_exit(4); /* the host went away */
}

static void copy_text(char* to, size_t size, const char* from) {
  size_t i = 0;
  for (; from && from[i] && i + 1 < size; ++i) to[i] = from[i];
  to[i] = 0;
}

static mrm_jc_controller controller; /* zeroed: not ready until a config arrives */

static void configure(const mrm_jc_config* config, uint32_t seq) {
  mrm_link_config_reply reply = {0};
  mrm_jc_problem problem = {"", "", ""};
  reply.status = mrm_jc_init(&controller, config, &problem);
  reply.seq = seq;
  copy_text(reply.gain, sizeof reply.gain, problem.gain);
  copy_text(reply.expected, sizeof reply.expected, problem.expected);
  write_full(&reply, sizeof reply);
}

int main(void) {
  in_fd = semi_open(":tt", 0);
  out_fd = semi_open(":tt", 4);
  TIMER0_RELOAD = 0xFFFFFFFFu;
  TIMER0_VALUE = 0xFFFFFFFFu;
  TIMER0_CTRL = 1u; /* enable, no interrupt: counts down from 2^32 - 1 */

  const uint32_t e0 = TIMER0_VALUE;
  const uint32_t e1 = TIMER0_VALUE;
  const mrm_link_hello hello = {
      MRM_LINK_MAGIC, MRM_LINK_VERSION, MRM_JC_ABI_VERSION, sizeof(mrm_jc_real), CPUID, BUILTIN_CONFIGS, e0 - e1, 0};
  write_full(&hello, sizeof hello);

  mrm_link_header h;
  while (read_full(&h, sizeof h)) {
    switch (h.kind) {
      case MRM_LINK_CONFIG: {
        mrm_jc_config config;
        if (!read_full(&config, sizeof config)) return 0;
        configure(&config, h.seq);
        break;
      }
      case MRM_LINK_CONFIG_BUILTIN: {
        uint32_t index;
        if (!read_full(&index, sizeof index)) return 0;
#if BUILTIN_CONFIGS > 0
        if (index < BUILTIN_CONFIGS) {
          configure(&mrm_firmware_configs[index], h.seq);
          break;
        }
#endif
        mrm_link_config_reply reply = {MRM_JC_BAD_CONFIG, h.seq, "builtin config", "an index below builtin_configs"};
        write_full(&reply, sizeof reply);
        break;
      }
      case MRM_LINK_RESET:
      case MRM_LINK_UPDATE: {
        mrm_link_signals in;
        if (!read_full(&in, sizeof in)) return 0;
        mrm_link_reply reply = {0, h.seq, 0, 0, 0};
        if (h.kind == MRM_LINK_RESET) {
          reply.status = mrm_jc_reset(&controller, &in.signals);
        } else {
          test_failure();
          mrm_jc_real u = in.signals.u_prev;
          const uint32_t t0 = TIMER0_VALUE;
          reply.status = mrm_jc_update(&controller, &in.signals, in.dt, &u);
          const uint32_t t1 = TIMER0_VALUE;
          reply.ticks = t0 - t1;
          reply.u = u;
        }
        write_full(&reply, sizeof reply);
        break;
      }
      case MRM_LINK_EXIT:
        return 0;
      default:
        semi_log("mrm firmware: unknown frame kind on the link\n");
        return 3;
    }
  }
  return 0; /* the host closed the stream */
}
