build-f16/host/tool/obj/kernel/rmk_move.o: kernel/rmk_move.c \
 kernel/rmk_move.h kernel/rmk_config.h kernel/rmk_status.h \
 arena/rmk_arena.h kernel/rmk_mesh2.h kernel/rmk_math.h kernel/rmk_sdf.h \
 kernel/rmk_ops.h kernel/rmk_density.h kernel/rmk_smooth.h \
 kernel/rmk_bgrid.h port/rmk_port.h kernel/rmk_slots.h \
 kernel/rmk_predicates.h
kernel/rmk_move.h:
kernel/rmk_config.h:
kernel/rmk_status.h:
arena/rmk_arena.h:
kernel/rmk_mesh2.h:
kernel/rmk_math.h:
kernel/rmk_sdf.h:
kernel/rmk_ops.h:
kernel/rmk_density.h:
kernel/rmk_smooth.h:
kernel/rmk_bgrid.h:
port/rmk_port.h:
kernel/rmk_slots.h:
kernel/rmk_predicates.h:
