/* Firmware configuration: single precision, 16-bit indices
 * (at most 21844 triangles, see rmk_mesh2.h). */
#define RMK_REAL_DOUBLE 0
#define RMK_INDEX_BITS 16
