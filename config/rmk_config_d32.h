/* Desktop / large-firmware configuration: double precision, 32-bit indices. */
#define RMK_REAL_DOUBLE 1
#define RMK_INDEX_BITS 32
