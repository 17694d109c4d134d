/* QEMU mps2-an386 (Cortex-M4F, AN386 FPGA image), as `info mtree` of QEMU 7.2 shows it:
 *   0x00000000-0x003fffff  ZBT SSRAM1, 4 MiB (the code memory; -kernel loads the ELF here)
 *   0x20000000-0x203fffff  ZBT SSRAM2 and 3, 4 MiB (data)
 *   0x01000000 block RAM 16 KiB, 0x21000000 PSRAM 16 MiB (unused here)
 * A real part is smaller: the script checks the image against the budgets it states. */
MEMORY
{
  FLASH : ORIGIN = 0x00000000, LENGTH = 4M
  RAM   : ORIGIN = 0x20000000, LENGTH = 4M
}
