/* mps2.ld - linker script for QEMU mps2-an386 (Cortex-M4F) AND mps2-an500 (Cortex-M7).
 *
 * Memory map (verified with `info mtree -f` on QEMU 7.2, identical for both boards here):
 *   0x00000000 .. 0x003FFFFF  ZBT SSRAM1, 4 MiB (RAM in QEMU; vector table must be at 0, VTOR resets to 0)
 *   0x20000000 .. 0x203FFFFF  ZBT SSRAM2&3, 4 MiB  -> data/bss/heap/stack
 *   an386 only: 0x01000000 16K block RAM, 0x21000000 16 MiB PSRAM
 *   an500 only: 0x60000000 16 MiB PSRAM  (0x21000000 is NOT RAM on an500!)
 * Using only the two common regions lets one script serve both machines.
 *
 * QEMU's ELF loader places each PT_LOAD segment at its *physical* (LMA) address, so
 * .data is loaded at its LMA in CODE and copied to RAM by Reset_Handler, exactly as on
 * real flash-based hardware.
 */
MEMORY
{
  CODE (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
  RAM  (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}

ENTRY(Reset_Handler)

STACK_SIZE = 64K;

SECTIONS
{
  .text :
  {
    KEEP(*(.isr_vector))          /* must be first: initial SP + reset vector at 0x0 */
    *(.text .text.*)
    *(.rodata .rodata.*)
    KEEP(*(.init)) KEEP(*(.fini))
    . = ALIGN(4);
  } > CODE

  /* unwind tables (present even with -fno-exceptions because libstdc++/libgcc have them) */
  .ARM.extab : { *(.ARM.extab* .gnu.linkonce.armextab.*) } > CODE
  .ARM.exidx : { __exidx_start = .; *(.ARM.exidx* .gnu.linkonce.armexidx.*) __exidx_end = .; } > CODE

  .preinit_array : { PROVIDE_HIDDEN(__preinit_array_start = .); KEEP(*(.preinit_array*)) PROVIDE_HIDDEN(__preinit_array_end = .); } > CODE
  .init_array    : { PROVIDE_HIDDEN(__init_array_start = .); KEEP(*(SORT(.init_array.*))) KEEP(*(.init_array*)) PROVIDE_HIDDEN(__init_array_end = .); } > CODE
  .fini_array    : { PROVIDE_HIDDEN(__fini_array_start = .); KEEP(*(SORT(.fini_array.*))) KEEP(*(.fini_array*)) PROVIDE_HIDDEN(__fini_array_end = .); } > CODE

  .data : ALIGN(8)
  {
    __data_start__ = .;
    *(.data .data.*)
    . = ALIGN(8);
    __data_end__ = .;
  } > RAM AT > CODE
  __data_load__ = LOADADDR(.data);

  .bss (NOLOAD) : ALIGN(8)
  {
    __bss_start__ = .;
    *(.bss .bss.*) *(COMMON)
    . = ALIGN(8);
    __bss_end__ = .;
  } > RAM

  /* heap: from `end` upward (newlib/rdimon _sbrk uses the symbol `end` and refuses to pass SP) */
  . = ALIGN(8);
  end = .;  PROVIDE(__end__ = .);

  __StackTop   = ORIGIN(RAM) + LENGTH(RAM);
  __StackLimit = __StackTop - STACK_SIZE;
  ASSERT(end <= __StackLimit, "RAM overflow: data+bss collide with stack")
}
